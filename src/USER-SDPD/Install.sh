# Install/uninstall the USER-SDPD package files for LAMMPS's legacy make build:
#   cd lammps/src && ln -s /path/to/USER-SDPD-repo/src/USER-SDPD . && make yes-user-sdpd
# mode = 0/1/2 for uninstall/install/update, as in every LAMMPS package

mode=$1

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    cp $1 ..
    if (test $mode = 2) then
      echo "  updating src/$1"
    fi
  fi
}

# the plugin entry point belongs to sdpdplugin.so only, never to lmp
for file in *.cpp *.h; do
  test "$file" = sdpdplugin.cpp && continue
  action $file
done

# compute hydrocluster links FFTW3 directly: add/remove -lfftw3 in Makefile.package
if (test $mode = 1) then
  if (test -e ../Makefile.package) then
    sed -i -e 's/[^ \t]*-lfftw3[^ \t]* //' ../Makefile.package
    sed -i -e 's|^PKG_SYSLIB =[ \t]*|&-lfftw3 |' ../Makefile.package
  fi
elif (test $mode = 0) then
  if (test -e ../Makefile.package) then
    sed -i -e 's/[^ \t]*-lfftw3[^ \t]* //' ../Makefile.package
  fi
fi
