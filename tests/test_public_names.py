"""The public names of `lgp`: `__all__` (written out for linters and type checkers) lists exactly
the lazily loaded exports and the errors, and every one of them resolves."""

import lgp


def test_all_lists_the_exports_and_errors():
    errors = {"InputError", "LgpError", "OptionError"}
    assert sorted(lgp.__all__) == sorted(set(lgp._EXPORTS) | errors)
    assert len(lgp.__all__) == len(set(lgp.__all__))


def test_every_public_name_resolves():
    for name in lgp.__all__:
        assert getattr(lgp, name) is not None, name
