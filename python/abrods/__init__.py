"""abrods: self-propelled polar rods and V-shaped traps (cm, s, radians).

The simulator is the extension abrods._core, whose names this package re-exports
(docs/python.md); the readings of sweeps are abrods.analysis. A tools-only install has no
extension: `import abrods` works, and asking it for the simulator says what to install."""
try:
    from . import _core
except ImportError as missing:  # the command-line tools' install: abrods.analysis only
    _why = str(missing)

    def __getattr__(name: str):
        if name.startswith("__"):
            raise AttributeError(name)
        raise ImportError(f"abrods.{name}: the simulator's extension abrods._core is not "
                          f"installed ({_why}): cmake --install build --component python")
else:
    globals().update({k: getattr(_core, k) for k in dir(_core) if not k.startswith("_")})
    __doc__ = _core.__doc__
