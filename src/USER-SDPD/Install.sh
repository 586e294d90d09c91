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
