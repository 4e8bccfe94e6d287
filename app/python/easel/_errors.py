"""The exceptions and warnings of the easel module.

Every failure raises :class:`Error` (a ``RuntimeError``) with the one-line reason the ``easel`` command line
prints. Where Python has a natural kind of error, the exception is that kind too: an unknown name is also a
``KeyError``, a value of the wrong type a ``TypeError``, an unusable value a ``ValueError``.
"""

__all__ = ["Error", "UnknownNameError", "WrongTypeError", "BadValueError", "EaselWarning", "ClampWarning"]


class Error(RuntimeError):
    """A failed operation: the message is the command line's one-line reason."""


class UnknownNameError(Error, KeyError):
    """An unknown parameter, node, material, channel, style, preset or render target."""

    def __str__(self):
        # KeyError would quote the message; it is a sentence.
        return str(self.args[0]) if self.args else ""


class WrongTypeError(Error, TypeError):
    """A value of the wrong type for its declaration (a string for a number, ...)."""


class BadValueError(Error, ValueError):
    """A value of the right type that cannot be used (not finite, no such option, a bad size)."""


class EaselWarning(UserWarning):
    """What the command line prints as a warning (a preset's unknown key, a dab that painted nothing)."""


class ClampWarning(EaselWarning):
    """A value was brought into its declared range."""
