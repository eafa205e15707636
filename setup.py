"""the build step of pyproject.toml: drives the project's cmake (the same build as
tools/build.sh, into build/ or $TALUS_BUILD_DIR) and installs the package it lays out."""
import os
import shutil
import subprocess
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    """the compiled step of `build` (run since the distribution says it has one)."""

    def run(self):
        build = Path(os.environ.get("TALUS_BUILD_DIR", ROOT / "build"))
        subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build),
                               "-DCMAKE_BUILD_TYPE=Release"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_core",
                               "-j", str(os.cpu_count() or 1)])
        shutil.copytree(build / "python" / "talus", Path(self.build_lib) / "talus",
                        dirs_exist_ok=True)


class BinaryDistribution(Distribution):
    """the wheel holds a compiled module: tagged for this python and platform."""

    def has_ext_modules(self):
        return True


# setuptools's own build folder inside cmake's, apart from its files.
setup(cmdclass={"build_ext": CMakeBuild}, distclass=BinaryDistribution, packages=[],
      options={"build": {"build_base": "build/setuptools"}})
