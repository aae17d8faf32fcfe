"""The package's build backend: setuptools' (setup.py drives the CMake build),
with a clear message when the environment lacks what a build without
isolation needs, instead of a traceback inside pip."""
try:
    import setuptools.build_meta as _setuptools
    import wheel  # noqa: F401 (setuptools builds wheels with it)
except ImportError as e:
    raise ImportError(
        "building ltl2cbf needs setuptools and wheel in this Python's environment (missing: %s): "
        "python -m pip install setuptools wheel, or on Debian use a venv made with --system-site-packages "
        "(python3-setuptools, python3-wheel); without --no-build-isolation pip fetches them from an index" % e.name
    ) from e

from setuptools.build_meta import *  # noqa: F401,F403,E402 (the PEP 517 hooks)
