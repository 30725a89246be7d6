#!/usr/bin/env bash
# Builds the Debian package (cpack -G DEB, libarap shared, in build-deb), installs it with apt-get, and runs the
# installed `arap --version` and one `arap deform` from a folder outside the checkout, so that nothing of the build
# folder is used; then builds tests/install/consumer against the installed package and runs it. Exits non-zero on
# any failure.
#
#   .ci/package.sh [BUILD_FOLDER]      (default build-deb)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-deb}
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"

bash .ci/install-deps.sh dpkg-dev
mkdir -p "$build"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr -DBUILD_SHARED_LIBS=ON -DARAP_BUILD_TESTS=OFF \
  -DARAP_BUILD_BENCH=OFF -DARAP_BUILD_PYTHON=OFF > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j2
rm -f "$build"/arap_*.deb
(cd "$build" && cpack -G DEB)
deb=$(ls "$build"/arap_*.deb)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Architecture Depends
# Its manual page (looked for in the package: minimal images may exclude /usr/share/man from what dpkg unpacks).
contents=$(dpkg-deb --contents "$deb")  # Whole first, as ldd's below.
grep -q "/usr/share/man/man1/arap.1.gz" <<< "$contents" ||
  { echo "package: $deb holds no manual page" >&2; exit 1; }
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --reinstall "$(realpath "$deb")" >&2

root=$(pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp data/bar.off data/bar.json "$scratch/"
cd "$scratch"
installed=$(command -v arap)
[[ $installed == /usr/bin/arap ]] || { echo "package: arap is $installed, not /usr/bin/arap" >&2; exit 1; }
arap --version
arap deform --scene bar.json -o bar_deformed.off
test -s bar_deformed.off
echo "package: the installed arap ran from $scratch"
# A program of someone else's, built against the installed package alone (libarap shared, from /usr).
cmake -S "$root/tests/install/consumer" -B consumer -G Ninja -DCMAKE_BUILD_TYPE=Release > consumer.log 2>&1 ||
  { cat consumer.log >&2; exit 1; }
cmake --build consumer > consumer-build.log 2>&1 || { cat consumer-build.log >&2; exit 1; }
# ldd's output is read whole first: `ldd | grep -q` under pipefail fails at random, when grep stops reading at its
# match and ldd, still writing, dies of SIGPIPE.
libraries=$(ldd consumer/arap_consumer)
grep -Eq "libarap.so.0 => (/usr)?/lib/" <<< "$libraries" ||
  { echo "$libraries" >&2; echo "package: the consumer does not use the installed libarap" >&2; exit 1; }
consumer/arap_consumer
