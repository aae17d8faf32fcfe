"""Builds the extension ltl2cbf._ltl2cbf with the project's CMake build, for
the interpreter running this (its ABI), and packages it with the module's
pure-Python files. The version is the project's, from its CMakeLists.txt.

Environment: LTL2CBF_CMAKE_BUILD_DIR (the CMake build directory, reused if
it exists; default: under setuptools' build_temp), LTL2CBF_CMAKE_ARGS (extra
configure arguments, space-separated), LTL2CBF_BUILD_JOBS (parallel jobs;
default: every core)."""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        found = re.search(r"project\(ltl2cbf VERSION ([0-9.]+)", f.read())
    if not found:
        sys.exit("setup.py: no `project(ltl2cbf VERSION ...)` in %s" % os.path.join(ROOT, "CMakeLists.txt"))
    return found.group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures the project (tests off) and builds only the _ltl2cbf target."""

    def build_extension(self, ext):
        if shutil.which("cmake") is None:
            sys.exit("setup.py: building ltl2cbf needs CMake and the project's Debian packages "
                     "(the README's set-up commands install them)")
        build = os.path.abspath(os.environ.get("LTL2CBF_CMAKE_BUILD_DIR") or os.path.join(self.build_temp, "cmake"))
        os.makedirs(build, exist_ok=True)
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DLTL2CBF_BUILD_TESTS=OFF",
                     "-DPython_EXECUTABLE=" + sys.executable]
        if shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        configure += os.environ.get("LTL2CBF_CMAKE_ARGS", "").split()
        jobs = os.environ.get("LTL2CBF_BUILD_JOBS") or str(os.cpu_count() or 1)
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", build, "--target", "_ltl2cbf", "--parallel", jobs], check=True)
        built = os.path.join(build, "python", "ltl2cbf")
        names = [n for n in os.listdir(built) if n.startswith("_ltl2cbf") and n.endswith((".so", ".pyd"))]
        if len(names) != 1:
            sys.exit("setup.py: expected one built extension in %s, found %s" % (built, names))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(built, names[0]), target)


setup(
    version=project_version(),
    packages=["ltl2cbf"],
    ext_modules=[CMakeExtension("ltl2cbf._ltl2cbf")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
