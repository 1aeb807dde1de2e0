"""setuptools driving CMake for `pip install --no-build-isolation .` (see pyproject.toml).

The wheel holds what an installed castor is, in the same layout as a Debian package or a
`cmake --install` prefix, so that castor finds its data the same way (core/data_paths.hpp):
  castor/                    the Python package, its extension _castor.*.so beside it
  <data>/bin/castor          the command line            -> <venv>/bin/castor
  <data>/lib/castor/         the renderer's module       -> <venv>/lib/castor/
  <data>/share/castor/       scenes, meshes, data, docs  -> <venv>/share/castor/

Environment:
  CASTOR_CMAKE_BUILD_DIR  a build tree already configured for this interpreter (e.g. the
                          default preset's build/default); it is built, not reconfigured.
                          Default: build/pip, configured here (Release, no tests or benchmarks).
  CMAKE_BUILD_PARALLEL_LEVEL  jobs for the build (default: the number of cores).
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def _cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(castor VERSION ([0-9.]+)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(castor VERSION ...)")
    return m.group(1)


def _run(cmd, **kw):
    print("setup.py: " + " ".join(str(c) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True, **kw)


class CMakeExtension(Extension):
    """The extension castor._castor, built by CMake (python/CMakeLists.txt), not by setuptools."""

    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def run(self):
        ext_suffix = sysconfig.get_config_var("EXT_SUFFIX")
        build_dir = os.environ.get("CASTOR_CMAKE_BUILD_DIR")
        if build_dir:
            build_dir = pathlib.Path(build_dir).resolve()
            if not (build_dir / "CMakeCache.txt").exists():
                raise RuntimeError(f"CASTOR_CMAKE_BUILD_DIR={build_dir}: not a configured CMake build tree")
            cache = (build_dir / "CMakeCache.txt").read_text()
            targets = ["castor", "castor_python"]
            if not re.search(r"^CASTOR_BUILD_RENDER:\w+=OFF$", cache, re.M):
                targets.append("castor_render_module")
            if not re.search(r"^CASTOR_BUILD_PYTHON:\w+=ON$", cache, re.M):
                raise RuntimeError(f"CASTOR_CMAKE_BUILD_DIR={build_dir}: configured without CASTOR_BUILD_PYTHON")
        else:
            build_dir = ROOT / "build" / "pip"
            targets = []
            _run(["cmake", "-S", ROOT, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                  "-DCASTOR_BUILD_TESTS=OFF", "-DCASTOR_BUILD_BENCHMARKS=OFF", "-DCASTOR_BUILD_PYTHON=ON",
                  f"-DPython3_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        _run(["cmake", "--build", build_dir, "-j", jobs] + (["--target"] + targets if targets else []))

        staging = pathlib.Path(self.build_temp).resolve() / "castor_install"
        shutil.rmtree(staging, ignore_errors=True)
        for component in ("runtime", "python"):
            _run(["cmake", "--install", build_dir, "--prefix", staging, "--component", component, "--strip"])

        # The extension and the package's files from CMake's install, into the wheel's castor/.
        extensions = list(staging.glob("lib/python*/*-packages/castor/_castor*.so"))
        if len(extensions) != 1:
            raise RuntimeError(f"castor's install put {len(extensions)} Python extensions under {staging}/lib")
        if not extensions[0].name.endswith(ext_suffix):
            raise RuntimeError(f"{extensions[0].name} was built for another Python than {sys.executable} "
                               f"(which loads *{ext_suffix}); configure the build tree with -DPython3_EXECUTABLE={sys.executable}")
        target = pathlib.Path(self.get_ext_fullpath("castor._castor"))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(extensions[0], target)

        # Everything else goes to the environment's prefix as the wheel's data.
        data_files = {}
        for path in sorted(staging.rglob("*")):
            rel = path.relative_to(staging)
            if path.is_dir() or rel.parts[:1] == ("lib",) and len(rel.parts) > 1 and rel.parts[1].startswith("python"):
                continue
            data_files.setdefault(str(rel.parent), []).append(str(path))
        if "bin" not in data_files or not any(k.startswith("share/castor/scenes") for k in data_files):
            raise RuntimeError(f"castor's install into {staging} has no bin/castor or share/castor/scenes")
        self.distribution.data_files = sorted(data_files.items())


version = _cmake_version()
setup(version=version, ext_modules=[CMakeExtension("castor._castor")], cmdclass={"build_ext": CMakeBuild})
