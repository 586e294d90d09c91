#!/bin/bash
# Runs USER-SDPD's Install.sh the way LAMMPS's "make yes-user-sdpd" / "no-user-sdpd"
# do (cd src/USER-SDPD; sh Install.sh 1|0) in a scratch src/ tree and checks the result.
set -eu
pkg=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch/src/USER-SDPD"
cp "$pkg"/* "$scratch/src/USER-SDPD/"
printf 'PKG_INC =\nPKG_SYSLIB =\n' > "$scratch/src/Makefile.package"
cd "$scratch/src/USER-SDPD"
sh Install.sh 1
grep -q "^PKG_SYSLIB = *-lfftw3" ../Makefile.package || { echo "FAIL: -lfftw3 not added to Makefile.package"; exit 1; }
for f in pair_sdpd_quintic.cpp pair_sdpd_quintic.h sdpd_kernel.h sdpd_random.h; do
  [ -f "../$f" ] || { echo "FAIL: make yes-user-sdpd did not install $f"; exit 1; }
done
[ ! -e ../sdpdplugin.cpp ] || { echo "FAIL: the plugin entry point must not go into lmp"; exit 1; }
sh Install.sh 0
grep -q "fftw3" ../Makefile.package && { echo "FAIL: -lfftw3 left in Makefile.package"; exit 1; }
[ -z "$(ls ../*.cpp ../*.h 2>/dev/null)" ] || { echo "FAIL: make no-user-sdpd left files"; exit 1; }
echo "Install.sh: install and uninstall OK"
