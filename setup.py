"""pip install . --no-build-isolation: the Python module without CMake (docs/python.md), with
Debian's setuptools and pybind11. CMake (PROXEMICS_WITH_PYTHON) is the build the tests use."""

import glob
import os
import re

from pybind11.setup_helpers import ParallelCompile, Pybind11Extension, build_ext
from setuptools import setup

HERE = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(HERE, "include", "proxemics", "version.hpp"), encoding="utf-8") as f:
        text = f.read()
    return ".".join(re.search(rf"#define PROXEMICS_VERSION_{part} (\d+)", text).group(1)
                    for part in ("MAJOR", "MINOR", "PATCH"))


def eigen_include():
    for candidate in (os.environ.get("EIGEN3_INCLUDE_DIR", ""), "/usr/include/eigen3",
                      "/usr/local/include/eigen3"):
        if candidate and os.path.isfile(os.path.join(candidate, "Eigen", "Core")):
            return candidate
    raise RuntimeError("Eigen 3.4 not found: install libeigen3-dev or set EIGEN3_INCLUDE_DIR")


ParallelCompile("PROXEMICS_JOBS", default=0).install()  # the TUs compile in parallel

setup(
    name="proxemics",
    version=version(),
    description="Learning proxemics for personalized human-robot social interaction",
    license="BSD-3-Clause",
    packages=["proxemics"],
    package_dir={"proxemics": "python/proxemics"},
    ext_modules=[
        Pybind11Extension("proxemics._core", sorted(glob.glob("python/src/*.cpp")),
                          include_dirs=[os.path.join(HERE, "include"), eigen_include()],
                          cxx_std=17)
    ],
    cmdclass={"build_ext": build_ext},
    install_requires=["numpy"],
    python_requires=">=3.7",
    zip_safe=False,
)
