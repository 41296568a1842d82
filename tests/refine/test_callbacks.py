"""Our ca.Callback subclasses name nothing that ca.Function already has, except CasADi's own
Callback hooks (get_n_in, eval, get_jacobian, ...): a method or attribute named like a
ca.Function method (VectorFunction once kept its Jacobian callable as `jacobian`) silently
replaces what CasADi and its users call. mypy reports such an override only when its signature
is incompatible; this test reports every one, methods and instance attributes alike."""

from __future__ import annotations

import casadi as ca
import coal
import numpy as np

from lgp.geometry.distance import PairDistances
from lgp.refinement.callbacks import MatrixFunction, VectorFunction
from lgp.refinement.nlp import _Stop
from lgp.resources import Limits

#: the methods ca.Callback adds for a subclass to override (construct and the SWIG plumbing aside)
HOOKS = {n for n in vars(ca.Callback) if not n.startswith("_")} - {"construct", "thisown", "type_name"}
#: what a subclass must not shadow: everything a ca.Function has that is not a hook
TAKEN = {n for n in dir(ca.Function) if not n.startswith("__")} - HOOKS


def _ours(cls: type) -> list[type]:
    """The lgp classes below `cls`, recursively."""
    out = []
    for sub in cls.__subclasses__():
        if sub.__module__.startswith("lgp."):
            out.append(sub)
        out += _ours(sub)
    return out


def _shadowed(obj: ca.Callback) -> set[str]:
    """Names of `obj` (its own attributes and those of its lgp classes) that a ca.Function has."""
    names = set(vars(obj))
    for cls in type(obj).__mro__:
        if cls.__module__.startswith("lgp."):
            names |= set(vars(cls))
    return names & TAKEN


def _instances() -> list[ca.Callback]:
    """One of each of our callbacks, the Jacobian ones made by CasADi through Function.jacobian."""
    square = VectorFunction("square", 2, 2, lambda x: x**2, lambda x: 2 * x,
                            lambda: ca.Sparsity.diag(2))
    matrix = MatrixFunction("scaled", (2, 2), lambda x, lam: x * lam, ca.Sparsity.diag(2))
    spheres = PairDistances([coal.Sphere(0.1)], [coal.Sphere(0.2)])
    stop = _Stop(Limits(), 2, 1)
    square.jacobian()  # builds the Jacobian callbacks
    spheres.jacobian()
    return [square, *square._jacobians, matrix, spheres, *spheres._jacobians, stop]


def test_hooks_are_what_casadi_documents() -> None:
    assert {"get_n_in", "get_n_out", "eval", "eval_buffer", "get_sparsity_in", "get_sparsity_out",
            "has_jacobian", "get_jacobian", "has_jac_sparsity", "get_jac_sparsity"} <= HOOKS
    assert {"jacobian", "sparsity_in", "size1_out", "call", "name"} <= TAKEN


def test_no_callback_shadows_a_function_attribute() -> None:
    made = _instances()
    leaves = {cls for cls in _ours(ca.Callback) if not _ours(cls)}  # the bases are in their MROs
    assert {type(obj) for obj in made} == leaves  # every callback class of ours is covered
    shadowed = {type(obj).__name__: _shadowed(obj) for obj in made}
    assert not any(shadowed.values()), shadowed


def test_function_jacobian_of_a_vector_function_is_its_jacobian() -> None:
    """ca.Function.jacobian, which a `jacobian` attribute used to hide, gives ∂(x²)/∂x = 2 diag(x)."""
    square = VectorFunction("square", 2, 2, lambda x: x**2, lambda x: 2 * x,
                            lambda: ca.Sparsity.diag(2))
    x = np.array([1.5, -2.0])
    jac = square.jacobian()
    assert np.allclose(np.array(jac(x, square(x))), np.diag(2 * x))
