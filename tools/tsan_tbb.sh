#!/usr/bin/env bash
# Builds Debian's own oneTBB source, the version of the installed libtbb-dev,
# with -fsanitize=thread into PREFIX, so that ThreadSanitizer sees TBB's
# hand-offs between threads (Debian's binary libtbb is not instrumented, and
# every task it passes to a worker would look like a race).
#   tools/tsan_tbb.sh PREFIX
# apt fetches the source through a list of its own under PREFIX: the system's
# apt configuration is not changed. Does nothing when PREFIX already holds it.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: tools/tsan_tbb.sh PREFIX" >&2; exit 2; }
prefix=$(mkdir -p "$1" && cd "$1" && pwd)
version=$(dpkg-query -W -f='${Version}' libtbb-dev)
stamp="$prefix/version"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ] && [ -f "$prefix/lib/cmake/TBB/TBBConfig.cmake" ]; then
  exit 0
fi

work="$prefix/source"
rm -rf "$work" && mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/parts"
. /etc/os-release
cat >"$work/debian-src.sources" <<EOF
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $VERSION_CODENAME $VERSION_CODENAME-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
apt=(apt-get -qq -o "Dir::Etc::SourceList=$work/debian-src.sources" -o "Dir::Etc::SourceParts=$work/parts"
     -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache")
echo "tsan_tbb.sh: building oneTBB $version with -fsanitize=thread in $prefix"
"${apt[@]}" update
(cd "$work" && "${apt[@]}" -o APT::Sandbox::User=root source --download-only "onetbb=$version" &&
  dpkg-source -x --no-check ./*.dsc tree >/dev/null)
cmake -S "$work/tree" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
  -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF \
  -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
if ! cmake --build "$work/build" -j "$(nproc 2>/dev/null || echo 2)" >"$work/build.log" 2>&1; then
  tail -n 30 "$work/build.log" >&2
  exit 1
fi
cmake --install "$work/build" >/dev/null
echo "$version" >"$stamp"
rm -rf "$work"
