#!/usr/bin/env bash
# The public headers (include/mdn/mdn.hpp and what it includes) pull in no heavy or private
# dependency: the compiler lists every header they include, and none may come from LibTorch,
# cairo, cgif, libzip, zlib, fmt, nlohmann-json or CLI11. Usage: check_public_headers.sh CXX SOURCE_DIR EIGEN_INCLUDE_DIRS
set -euo pipefail
cxx=$1 src=$2 eigen=$3
flags=(-std=c++17 -M -I "$src/include" -I "$src/src")
IFS=';' read -ra dirs <<< "$eigen"
for d in "${dirs[@]}"; do flags+=(-I "$d"); done
deps=$("$cxx" "${flags[@]}" -x c++ "$src/include/mdn/mdn.hpp" | tr ' \\' '\n\n' | grep -v '^$')
bad=$(grep -E '/(torch|ATen|c10|cairo|cgif|fmt|nlohmann|CLI)/|/(zip|zipconf|zlib|cairo|cgif)\.h$' <<< "$deps" || true)
mdn_headers=$(grep -c 'src/mdn/' <<< "$deps" || true)
if [ -n "$bad" ]; then
  echo "public headers include private dependencies:"; echo "$bad"; exit 1
fi
echo "public headers: $mdn_headers mdn headers, no private dependency"
