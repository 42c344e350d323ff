"""The compiled deposition kernel (cg_kernel.cpp, built by CMake into build/postproc/) and the
choice between it and the numpy reference path.

`load()` returns the extension module, or None when it is not built; the directory searched is
$WETGRAN_BUILD/postproc (default: the repository's build/postproc). `backend(name)` resolves
'auto' | 'compiled' | 'numpy' to the one to use, saying once on stderr when 'auto' falls back.
"""
import importlib.machinery
import importlib.util
import os
import sys

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_module = None
_searched = False
_warned = False


def build_dir():
    return os.path.join(os.environ.get("WETGRAN_BUILD", os.path.join(_ROOT, "build")), "postproc")


def load():
    """The compiled kernel module, or None if it is not built for this interpreter."""
    global _module, _searched
    if not _searched:
        _searched = True
        directory = build_dir()
        tag = "_cg_kernel" + (importlib.machinery.EXTENSION_SUFFIXES[0])
        path = os.path.join(directory, tag)
        if os.path.exists(path):
            spec = importlib.util.spec_from_file_location("_cg_kernel", path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            _module = module
    return _module


def backend(name="auto"):
    """'compiled' or 'numpy' for a requested backend name."""
    global _warned
    if name not in ("auto", "compiled", "numpy"):
        raise ValueError("backend must be 'auto', 'compiled' or 'numpy' (got {!r})".format(name))
    if name == "numpy":
        return "numpy"
    if load() is not None:
        return "compiled"
    if name == "compiled":
        raise RuntimeError("the compiled coarse-graining kernel is not built in {} "
                           "(bash scripts/setup.sh builds it)".format(build_dir()))
    if not _warned:
        _warned = True
        print("postproc: compiled kernel not found in {} (bash scripts/setup.sh builds it); "
              "using the numpy path, 20-50 times slower".format(build_dir()), file=sys.stderr)
    return "numpy"
