#!/usr/bin/env bash
# The installed package, proven: `cmake --install` the build into a fresh prefix, then against that
# prefix alone (no build tree, no source models: $MDN_MODELS unset) check that
#  - the installed `mdn` finds the installed models (mdn --version lists them under the prefix);
#  - examples/consumer configures with find_package(mdn), builds, and its C++ and C programs (the
#    README's examples) write the file the installed `mdn denoise` writes, byte for byte; and
#    with LibTorch hidden it configures with mdn::mdn alone and links no LibTorch;
#  - the C test (tests/capi/c_api_test.c) compiles with `pkg-config mdn` alone and passes;
#  - the Python test (tests/python/test_mdn.py) and the README's Python example pass with the
#    module imported from the prefix.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR [DATA_DIR]
set -euo pipefail
build=$1 src=$2 work=$3 data=${4:-}
unset MDN_MODELS MDN_VIEWER_JS
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/mdn lib/libmdn.so include/mdn/mdn.h include/mdn/mdn.hpp include/mdn/core/clip.hpp lib/cmake/mdn/mdnConfig.cmake \
         lib/pkgconfig/mdn.pc share/mdn/models/mdn-denoiser.pt; do
  [ -e "$prefix/$f" ] || { echo "install: $f is missing from the prefix"; exit 1; }
done
"$prefix/bin/mdn" --version > "$work/version.txt"
grep -q "models in $prefix/share/mdn/models" "$work/version.txt" || { echo "install: mdn --version does not use the installed models:"; cat "$work/version.txt"; exit 1; }
echo "install: $(du -sh "$prefix" | cut -f1) in $prefix"

# A clip: a CMU take where the shared data is (the learned default), else a synthetic one.
clip=$work/take.bvh
if [ -n "$data" ] && [ -f "$data/cmu/02/02_01.bvh" ]; then
  cp "$data/cmu/02/02_01.bvh" "$clip"
else
  /usr/bin/python3 - "$clip" <<'PY'
import math, sys
with open(sys.argv[1], "w") as f:
    f.write("HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
            " JOINT knee\n {\n  OFFSET 0 -40 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -40 0\n  }\n }\n}\n"
            "MOTION\nFrames: 90\nFrame Time: 0.0333333\n")
    for t in range(90):
        j = 2.0 if t % 2 else -2.0
        f.write(f"{0.5 * t:g} 90 0 0 0 0 {30 * math.sin(0.2 * t) + j:g} 0 0\n")
PY
fi
"$prefix/bin/mdn" -q denoise "$clip" "$work/cli.bvh"

cmake -S "$src/examples/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer.log"
cmake --build "$work/consumer" >> "$work/consumer.log"
"$work/consumer/denoise_cpp" "$clip" "$work/cpp.bvh"
cmp "$work/cli.bvh" "$work/cpp.bvh" || { echo "install: the C++ example's file differs from mdn denoise's"; exit 1; }
"$work/consumer/denoise_c" "$clip" "$work/c.bvh"
cmp "$work/cli.bvh" "$work/c.bvh" || { echo "install: the C example's file differs from mdn denoise's"; exit 1; }

# Without LibTorch: the same project, Torch hidden from find_package, gets mdn::mdn alone (the
# classical methods) and a program that does not link LibTorch.
cmake -S "$src/examples/consumer" -B "$work/consumer_base" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_DISABLE_FIND_PACKAGE_Torch=ON > "$work/consumer_base.log"
cmake --build "$work/consumer_base" --target denoise_cpp >> "$work/consumer_base.log"
if ldd "$work/consumer_base/denoise_cpp" | grep -q torch; then echo "install: mdn::mdn alone links LibTorch"; exit 1; fi
"$work/consumer_base/denoise_cpp" "$clip" "$work/cpp_base.bvh" laplacian:lambda=0.5
"$prefix/bin/mdn" -q denoise "$clip" "$work/cli_laplacian.bvh" --method laplacian:lambda=0.5
cmp "$work/cli_laplacian.bvh" "$work/cpp_base.bvh" || { echo "install: mdn::mdn alone writes another file than mdn denoise"; exit 1; }

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
# shellcheck disable=SC2046
cc -std=c99 -Wall -Werror "$src/tests/capi/c_api_test.c" $(pkg-config --cflags --libs mdn) -lm -Wl,-rpath,"$prefix/lib" -o "$work/c_api_test"
mkdir -p "$work/capi"
"$work/c_api_test" "$work/capi"

export PYTHONPATH=$prefix/lib/python3/dist-packages
/usr/bin/python3 -c "import mdn, sys; assert mdn.__file__.startswith('$prefix'), mdn.__file__"
/usr/bin/python3 "$src/examples/python/denoise.py" "$clip" "$work/py.bvh"
cmp "$work/cli.bvh" "$work/py.bvh" || { echo "install: the Python example's file differs from mdn denoise's"; exit 1; }
/usr/bin/python3 "$src/tests/python/test_mdn.py" "$prefix/bin/mdn" "$work/python" "$data" 2> "$work/python.log" || { cat "$work/python.log"; exit 1; }
tail -1 "$work/python.log"

# pip install . (offline, Debian's setuptools and wheel; the build reused): into a fresh venv, the
# module and the models from the wheel, found from where the module is installed.
if /usr/bin/python3 -c "import ensurepip, setuptools, wheel" 2> /dev/null; then
  /usr/bin/python3 -m venv --system-site-packages "$work/venv"
  (cd "$src" && MDN_CMAKE_BUILD_DIR="$build" "$work/venv/bin/pip" install -q --no-build-isolation --no-index . > "$work/pip.log" 2>&1) ||
    { cat "$work/pip.log"; exit 1; }
  env -u PYTHONPATH "$work/venv/bin/python" -c "import mdn; assert mdn.__file__.startswith('$work/venv'), mdn.__file__; \
assert mdn.models_dir() == '$work/venv/share/mdn/models', mdn.models_dir(); \
assert any(m['name'] == 'mdn-denoiser' and m['available'] for m in mdn.methods())"
  echo "install: pip install --no-build-isolation . works offline into a venv"
else
  echo "install: pip install . not checked (python3-venv, python3-setuptools or python3-wheel missing)"
fi
echo "install: the package, the consumer, the C test and the Python test pass against $prefix"
