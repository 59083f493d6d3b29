"""SO(3) and SE(3) exponential and logarithm maps on CasADi SX, in pinocchio's conventions.

A quaternion is (qx, qy, qz, qw), scalar last, as in pinocchio's configuration vectors; a pose
coordinate is (x, y, z, qx, qy, qz, qw); a twist is (v, ω), linear first, in the LOCAL frame.
The maps reproduce pinocchio 4's Lie groups (``multibody/liegroup/special-euclidean.hxx`` and
``special-orthogonal.hxx``):

- SE(3) (``JointModelFreeFlyer``): ``integrate(q, ν) = q · exp6(ν)``, the exponential of
  se(3), not of R³ × SO(3): p' = p + R V(ω) v with V(ω) = I + (1 − cos θ)/θ² [ω]× +
  (θ − sin θ)/θ³ [ω]×², quaternion q' = q ⊗ exp(ω); pinocchio then flips q' to −q' when
  q'·q < 0 (a rotation step beyond π rad) and applies its first-order normalisation
  q' ← q' (3 − |q'|²)/2. ``difference(q0, q1) = log6(M0⁻¹ M1)``.
- SO(3) (``JointModelSpherical``): ``integrate(q, ω) = q ⊗ exp(ω)``, first-order normalised,
  with no flip; ``difference(q0, q1) = log3(q0* ⊗ q1)``.

``difference`` depends only on the rotations the quaternions stand for: it normalises them
and takes the representative of q0* ⊗ q1 with a non-negative scalar part, so q and −q, or
a scaled q, give the same tangent vector (pinocchio asserts unit norm; on unit quaternions the
two agree). The angle it returns is in [0, π]. The rotation of a quaternion is pinocchio's
(Eigen's) polynomial R(q) = I + 2 q_w [q_v]× + 2 [q_v]×², which is a rotation on unit
quaternions only, exactly as in pinocchio's forward kinematics.

Smoothness: every ratio that is 0/0 at zero rotation (sin(θ/2)/θ, (1 − cos θ)/θ², ...) is a
Taylor polynomial below a threshold and the closed form above it, chosen by ``ca.if_else``.
CasADi's ``if_else`` gives exact zeros for the branch not taken, in values and derivatives
(checked), and the closed form is moreover fed a harmless argument wherever the polynomial is
used, so no intermediate is infinite: values, Jacobians and Hessians are finite at θ = 0
(tests/test_freeflyer.py). Near the thresholds both branches agree to ~1e-13.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from math import factorial

import casadi as ca

from cto.symbolic.spatial import skew

# Below these arguments a ratio is its Taylor polynomial; the truncation errors there and the
# cancellation errors of the closed forms above are both under 1e-13 (relative), values and
# derivatives.
_SMALL_ANGLE_SQ = 0.1  # θ² in rad²
_SMALL_TAN_SQ = 1e-2  # tan²(θ/2)
_TERMS = 5
_ATAN_TERMS = 6  # of atan(√y)/√y in y = tan²(θ/2)

# Ratios of θ² = |ω|², each with its Taylor coefficients in θ².
_SIN_HALF_OVER = [(-1) ** k / (2 ** (2 * k + 1) * factorial(2 * k + 1)) for k in range(_TERMS)]  # sin(θ/2)/θ
_COS_HALF = [(-1) ** k / (4**k * factorial(2 * k)) for k in range(_TERMS)]  # cos(θ/2)
_ONE_MINUS_COS = [(-1) ** k / factorial(2 * k + 2) for k in range(_TERMS)]  # (1 − cos θ)/θ²
_MINUS_SIN = [(-1) ** k / factorial(2 * k + 3) for k in range(_TERMS)]  # (θ − sin θ)/θ³
# (1 − (θ/2) cot(θ/2))/θ² = Σ (−1)^m B_{2m+2} θ^{2m} / (2m+2)!, B the Bernoulli numbers.
_LOG_V_INV = [1 / 12, 1 / 720, 1 / 30240, 1 / 1209600, 1 / 47900160]


def _polynomial(x: ca.SX, coeffs: Sequence[float]) -> ca.SX:
    out = ca.SX(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        out = out * x + c
    return out


def _ratio(theta_sq: ca.SX, coeffs: Sequence[float], exact: Callable[[ca.SX], ca.SX]) -> ca.SX:
    """``exact(θ)`` for θ² ≥ the threshold, its Taylor polynomial in θ² below; the closed form
    is fed θ = 1 where it is not used (see the module doc)."""
    small = theta_sq < _SMALL_ANGLE_SQ
    theta = ca.sqrt(ca.if_else(small, 1.0, theta_sq))
    return ca.if_else(small, _polynomial(theta_sq, coeffs), exact(theta))


def quat_multiply(a: ca.SX, b: ca.SX) -> ca.SX:
    """Hamilton product a ⊗ b (4,) of quaternions (x, y, z, w): R(a ⊗ b) = R(a) R(b)."""
    av, aw, bv, bw = a[:3], a[3], b[:3], b[3]
    return ca.vertcat(aw * bv + bw * av + ca.cross(av, bv), aw * bw - ca.dot(av, bv))


def quat_conjugate(a: ca.SX) -> ca.SX:
    return ca.vertcat(-a[:3], a[3])


def quat_rotation(quat: ca.SX) -> ca.SX:
    """R(q) (3, 3) = I + 2 q_w [q_v]× + 2 [q_v]×²: Eigen's ``toRotationMatrix``, used by pinocchio
    as is (a rotation when |q| = 1)."""
    K = skew(quat[:3])
    return ca.SX.eye(3) + 2 * quat[3] * K + 2 * (K @ K)


def _unit_rotation(quat: ca.SX) -> ca.SX:
    """R(q / |q|) (3, 3): the rotation of any non-zero quaternion."""
    K = skew(quat[:3])
    return ca.SX.eye(3) + (2 / ca.sumsqr(quat)) * (quat[3] * K + K @ K)


def exp3(w: ca.SX) -> ca.SX:
    """exp(ω) as a unit quaternion (4,): (sin(θ/2) ω/θ, cos(θ/2)), θ = |ω|."""
    theta_sq = ca.sumsqr(w)
    vec = _ratio(theta_sq, _SIN_HALF_OVER, lambda t: ca.sin(t / 2) / t) * w
    return ca.vertcat(vec, _ratio(theta_sq, _COS_HALF, lambda t: ca.cos(t / 2)))


def exp6_translation(nu: ca.SX) -> ca.SX:
    """Translation (3,) of exp6(ν), ν = (v, ω): V(ω) v = v + a ω × v + b ω × (ω × v)."""
    v, w = nu[:3], nu[3:]
    theta_sq = ca.sumsqr(w)
    a = _ratio(theta_sq, _ONE_MINUS_COS, lambda t: (1 - ca.cos(t)) / t**2)
    b = _ratio(theta_sq, _MINUS_SIN, lambda t: (t - ca.sin(t)) / t**3)
    wxv = ca.cross(w, v)
    return v + a * wxv + b * ca.cross(w, wxv)


def _first_order_normalize(quat: ca.SX) -> ca.SX:
    """pinocchio's ``quaternion::firstOrderNormalize``: q (3 − |q|²)/2."""
    return quat * (3 - ca.sumsqr(quat)) / 2


def log3(quat: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The rotation vector ω (3,) of a quaternion, |ω| ∈ [0, π], and θ² = |ω|².

    Invariant to the sign and scale of ``quat``: with (u, c) the representative with c ≥ 0,
    ω = 2 atan2(|u|, c) u / |u|.
    """
    sign = ca.if_else(quat[3] >= 0, 1.0, -1.0)
    u, c = sign * quat[:3], sign * quat[3]
    n_sq = ca.sumsqr(u)
    small = n_sq < _SMALL_TAN_SQ * c**2  # tan²(θ/2) small (never true at c = 0)
    # f = atan2(|u|, c) / |u| = (1/c) Σ (−1)^k y^k / (2k + 1), y = tan²(θ/2) = |u|²/c².
    c_taylor = ca.if_else(small, c, 1.0)
    y = n_sq / c_taylor**2
    f_taylor = _polynomial(y, [(-1) ** k / (2 * k + 1) for k in range(_ATAN_TERMS)]) / c_taylor
    n_exact = ca.sqrt(ca.if_else(small, 1.0, n_sq))
    f = ca.if_else(small, f_taylor, ca.atan2(n_exact, c) / n_exact)
    return 2 * f * u, 4 * f**2 * n_sq


def so3_integrate(quat: ca.SX, w: ca.SX) -> ca.SX:
    """pinocchio's SO(3) integrate: q ⊗ exp(ω), first-order normalised (4,)."""
    return _first_order_normalize(quat_multiply(quat, exp3(w)))


def so3_difference(q0: ca.SX, q1: ca.SX) -> ca.SX:
    """pinocchio's SO(3) difference: log3(q0* ⊗ q1) (3,), the local ω with q0 ⊗ exp(ω) = ±q1."""
    return log3(quat_multiply(quat_conjugate(q0), q1))[0]


def se3_integrate(q: ca.SX, nu: ca.SX) -> ca.SX:
    """pinocchio's SE(3) integrate (7,): the pose q · exp6(ν), ν = (v, ω) (6,) in the local frame.

    The quaternion keeps pinocchio's sign (q'·q ≥ 0) and first-order normalisation; the flip
    happens only for rotation steps beyond π rad.
    """
    p, quat = q[:3], q[3:]
    e = exp3(nu[3:])
    e = ca.if_else(e[3] < 0, -e, e)  # q ⊗ e · q = e_w |q|²: pinocchio's q'·q ≥ 0
    return ca.vertcat(p + quat_rotation(quat) @ exp6_translation(nu), _first_order_normalize(quat_multiply(quat, e)))


def se3_difference(q0: ca.SX, q1: ca.SX) -> ca.SX:
    """pinocchio's SE(3) difference log6(M0⁻¹ M1) (6,) = (v, ω): q0 · exp6(v, ω) = q1.

    v = V(ω)⁻¹ Δp = Δp − ½ ω × Δp + β ω × (ω × Δp), Δp = R0ᵀ (p1 − p0), β = (1 − (θ/2) cot(θ/2))/θ².
    """
    w, theta_sq = log3(quat_multiply(quat_conjugate(q0[3:]), q1[3:]))
    dp = _unit_rotation(q0[3:]).T @ (q1[:3] - q0[:3])
    beta = _ratio(theta_sq, _LOG_V_INV, lambda t: 1 / t**2 - ca.cos(t / 2) / (2 * t * ca.sin(t / 2)))
    wxp = ca.cross(w, dp)
    return ca.vertcat(dp - 0.5 * wxp + beta * ca.cross(w, wxp), w)
