"""`pip install .`: the Python module `mdn`, built by this project's CMake (the target mdn_python),
and the shipped models in PREFIX/share/mdn/models, where the module looks for them. The build
folder is build/pip, or $MDN_CMAKE_BUILD_DIR (e.g. build/release, to reuse a build)."""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("MDN_CMAKE_BUILD_DIR") or os.path.join(ROOT, "build", "pip")
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                                   "-DMDN_BUILD_TESTS=OFF", "-DMDN_BUILD_BENCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", build, "--target", "mdn_python"])
        built = glob.glob(os.path.join(build, "python", "mdn*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one module in {build}/python, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    ext_modules=[Extension("mdn", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=[("share/mdn/models", sorted(glob.glob("models/*.pt") + glob.glob("models/*.json")))],
)
