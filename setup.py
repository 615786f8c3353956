"""Builds the Python module `arena` with the project's CMake (docs/python.md):

    pip install --no-build-isolation .

The extension arena._arena is built by the top-level CMakeLists.txt (ARENA_PYTHON, the library, neither the command
line nor the tests) in build-pip/ (or $ARENA_PIP_BUILD_DIR), not in the build/ of scripts/test.sh; libarena and its data
(share/arena: vehicle profiles) are copied into the package, where the module finds them ($ORIGIN).
"""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
BUILD = pathlib.Path(os.environ.get("ARENA_PIP_BUILD_DIR", ROOT / "build-pip")).resolve()


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = BUILD / "cmake"
        package = pathlib.Path(self.get_ext_fullpath(ext.name)).resolve().parent
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DARENA_PYTHON=ON", "-DARENA_PYTHON_BUNDLE=ON",
            "-DARENA_BUILD_TESTS=OFF", "-DARENA_BUILD_BENCHMARKS=OFF", "-DARENA_BUILD_APPS=OFF",
            f"-DPython3_EXECUTABLE={sys.executable}",
        ]
        if shutil.which("ninja") and not (build / "CMakeCache.txt").exists():
            configure += ["-G", "Ninja"]
        subprocess.check_call(configure)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_arena", "--parallel", jobs])

        staged = build / "python" / "arena"
        package.mkdir(parents=True, exist_ok=True)
        module = next(staged.glob("_arena*.so"))
        shutil.copy2(module, package / module.name)
        # libarena by its soname (what the module's NEEDED entry names), and the data it finds beside itself.
        library = next(p for p in build.glob("libarena.so.*") if p.name.count(".") == 2)
        shutil.copy2(library, package / library.name)
        data = package / "share" / "arena"
        if data.exists():
            shutil.rmtree(data)
        shutil.copytree(build / "share" / "arena", data)


setup(
    packages=["arena"],
    package_dir={"arena": "python/arena"},
    package_data={"arena": ["*.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("arena._arena")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
    options={"build": {"build_base": str(BUILD / "setuptools")}, "egg_info": {"egg_base": str(BUILD)}},
)
