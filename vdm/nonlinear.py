"""The pitch-plane car with end stops, a rebound/compression damper and a tyre that can lose contact.

Same coordinates, signs and static-equilibrium reference as the linear model
(:mod:`vdm.model`): ``q = [y_v, theta, y_rd, y_rt]`` up and nose-up positive,
every displacement from static equilibrium on a level road. Per axle (per-wheel
values times ``wheels``), with the suspension extension ``d = y_s - y_r`` [m]
(body point minus wheel, eq. 1-2; positive in rebound) and the tyre's dynamic
deflection ``y_r - y_p``:

* suspension force pulling the body down, eq. (12) extended::

      F_s = k_s d + c(d') d' + F_stop(d)
      c(d') = c_bump if d' <= 0 (compression), c_rebound if d' > 0
      F_stop = k_b (d + e_b)  if d < -e_b  (bump stop, clearance e_b)
             = k_r (d - e_r)  if d >  e_r  (rebound stop, clearance e_r), else 0

* tyre force on the wheel beyond its static value, eq. (10)-(11) extended::

      F_t = -k_t (y_r - y_p)   in contact
      F_t = -N_0               if lift-off is allowed and k_t (y_r - y_p) > N_0

  with ``N_0`` the static tyre load (body share by the lever rule plus the wheel's
  weight): the total contact force ``N_0 + F_t`` is then never negative;

* the motion, eq. (5)-(8) with an actuator force ``U`` per axle pushing body and
  wheel apart::

      m_v y_v''   = -F_sd - F_st + U_d + U_t
      J_v theta'' = -l_d F_sd + l_t F_st + l_d U_d - l_t U_t
      m_d y_rd''  =  F_sd - U_d + F_td
      m_t y_rt''  =  F_st - U_t + F_tt

How it is integrated, and why. Every force above is piecewise affine in the
state and the road, and continuous (a stop's force is zero at contact, the
damper's at zero velocity, the tyre's at the lift-off load). Between two changes
of *regime* (which stop is in contact, which way each damper moves, whether each
tyre touches, which controller branch is active) the car is a linear system with
a constant term, solved exactly for a road linear between samples, as the linear
path does (:func:`vdm.discrete.discretise_foh`, one set of matrices per regime,
cached). When the regime changes within a step, the switching instant is found
(regula falsi on the exact solution of the old regime, to about 1e-10 of the step)
and the step is finished in the new regime. So the only errors are the road's
piecewise-linear sampling, the same as the linear path's, and the location of
the switches: no integrator tolerance to tune, and a car that never leaves its
first regime gives the linear result to round-off.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .discrete import _modal_recursion, discretise_foh, foh_gains
from .model import matrices
from .outputs import output_map, row
from .parameters import Axle, Vehicle
from .statics import static_deflection

__all__ = ["AxleForces", "regime_of", "regimes_of", "integrate", "axle_forces", "rates"]

SWITCH_TOLERANCE = 1e-10
"""Relative position within a step to which a regime change is located."""

MAX_BISECTION_STEPS = 40
"""Bisection steps to locate a regime that is left and re-entered within one step."""


@dataclasses.dataclass(frozen=True)
class _AxleLaw:
    """One axle's per-axle (lumped) constants: lever arm sign and distance, rates, stops, static tyre load."""

    lever: float          # + l_d for the front, - l_t for the rear: y_s = y_v + lever theta
    spring: float         # [N/m]
    bump_damping: float   # [N s/m]
    rebound_damping: float
    bump_stop: tuple | None      # (clearance [m], stiffness [N/m]) per axle
    rebound_stop: tuple | None
    tire: float           # [N/m]
    lift_off: bool
    static_tire_load: float  # [N]
    wheel: int            # index of the wheel coordinate in q (2 front, 3 rear)
    deflection: np.ndarray  # (4,): the extension d = y_s - y_r over q (the output table's suspension deflection row)


def _law(vehicle: Vehicle, axle: Axle, lever: float, wheel: int, side: str) -> _AxleLaw:
    wheels = axle.wheels
    stop = lambda s: None if s is None else (s.clearance, s.stiffness * wheels)  # noqa: E731
    return _AxleLaw(lever, axle.spring_stiffness * wheels, axle.damping * wheels, axle.rebound_damping * wheels,
                    stop(axle.bump_stop), stop(axle.rebound_stop), axle.tire_stiffness * wheels, axle.tire_lift_off,
                    getattr(static_deflection(vehicle), f"{side}_wheel_load") * wheels, wheel, output_map(vehicle).position[row(f"{side}_suspension_deflection")])


@dataclasses.dataclass(frozen=True)
class _SwitchTable:
    """The car's own switching functions, ``s = W x + R road + c`` (one row each), and what each row's sign means.

    Per axle, in this order where they apply: the extension rate ``d'`` (bump and rebound
    damping differ; positive: rebound), the bump stop's penetration ``-d - e_b`` and the
    rebound stop's ``d - e_r`` (positive: in contact), the tyre's unloading
    ``k_t (y_r - y_p) - N_0`` (lift-off allowed; positive: in the air). The regime of the
    car's own elements is the sign pattern of these rows (:meth:`regime`); all are affine
    in the state and the road, so a whole block of samples is tested with one product.
    """

    state: np.ndarray     # W (s, 8)
    road: np.ndarray      # R (s, 2)
    constant: np.ndarray  # c (s,)
    meaning: tuple        # per row: (axle 0 front / 1 rear, "rebound" | "bump_stop" | "rebound_stop" | "lift_off")

    def values(self, x: np.ndarray, road: np.ndarray) -> np.ndarray:
        """(s,) for one state (8,) and its road (2,); (m, s) for (m, 8) and (m, 2)."""
        return x @ self.state.T + road @ self.road.T + self.constant

    def regime(self, positive) -> tuple:
        """``((damper, stop, contact) front, (...) rear)`` from the signs of :meth:`values` (True: > 0).

        damper 0 bump / 1 rebound; stop -1 bump / 0 none / 1 rebound; contact 1 on the road / 0 in the air.
        """
        axles = [[0, 0, 1], [0, 0, 1]]
        for (side, kind), on in zip(self.meaning, positive):
            if on:
                if kind == "rebound":
                    axles[side][0] = 1
                elif kind == "bump_stop":
                    axles[side][1] = -1
                elif kind == "rebound_stop":
                    axles[side][1] = 1
                else:
                    axles[side][2] = 0
        return tuple(map(tuple, axles))


def _switch_table(laws) -> _SwitchTable:
    rows = []
    for side, law in enumerate(laws):
        position = np.concatenate([law.deflection, np.zeros(4)])
        velocity = np.concatenate([np.zeros(4), law.deflection])
        if law.rebound_damping != law.bump_damping:  # one regime if both ways damp alike
            rows.append((velocity, 0.0, 0.0, (side, "rebound")))
        if law.bump_stop is not None:
            rows.append((-position, 0.0, -law.bump_stop[0], (side, "bump_stop")))
        if law.rebound_stop is not None:
            rows.append((position, 0.0, -law.rebound_stop[0], (side, "rebound_stop")))
        if law.lift_off:
            tyre = np.zeros(8)
            tyre[law.wheel] = law.tire
            rows.append((tyre, -law.tire, -law.static_tire_load, (side, "lift_off")))
    road = np.zeros((len(rows), 2))
    for i, (_, r, _, (side, _)) in enumerate(rows):
        road[i, side] = r
    state = np.array([r[0] for r in rows]).reshape(len(rows), 8)
    return _SwitchTable(state, road, np.array([r[2] for r in rows], dtype=float), tuple(r[3] for r in rows))


_LAWS: dict = {}


def _car(vehicle: Vehicle) -> tuple[tuple[_AxleLaw, _AxleLaw], _SwitchTable]:
    """Both axles' laws and the switching table, cached by the vehicle object's identity.

    Called for every switching test of a ride (thousands of times): hashing the nested
    frozen dataclass each time cost more than the test itself. The cache holds the
    vehicle, so its id cannot be reused while it is cached.
    """
    cached = _LAWS.get(id(vehicle))
    if cached is None or cached[0] is not vehicle:
        if len(_LAWS) >= 64:
            _LAWS.clear()
        laws = (_law(vehicle, vehicle.front, vehicle.front.cg_distance, 2, "front"),
                _law(vehicle, vehicle.rear, -vehicle.rear.cg_distance, 3, "rear"))
        cached = _LAWS[id(vehicle)] = (vehicle, laws, _switch_table(laws))
    return cached[1], cached[2]


def _laws(vehicle: Vehicle) -> tuple[_AxleLaw, _AxleLaw]:
    return _car(vehicle)[0]


def _extension(law: _AxleLaw, x: np.ndarray) -> tuple[float, float]:
    """Suspension extension d [m] and its rate [m/s] from the state x = [q, q'] (or many states, (m, 8))."""
    return x[..., :4] @ law.deflection, x[..., 4:] @ law.deflection


def regime_of(vehicle: Vehicle, x: np.ndarray, road: np.ndarray, controller=None) -> tuple:
    """The regime (a hashable key) of the car in state ``x`` over road heights ``road`` (front, rear) [m]."""
    table = _car(vehicle)[1]
    key = table.regime(table.values(np.asarray(x), np.asarray(road)) > 0)
    if controller is not None:
        key += (controller.regime(vehicle, x),)
    return key


def _axle_rows(law: _AxleLaw, regime: tuple[int, int, int]):
    """The axle's suspension force F_s = a.x + b (a over the 8 states) and tyre force F_t = t.x + r.u + s in ``regime``."""
    damper, stop, contact = regime
    position = np.concatenate([law.deflection, np.zeros(4)])
    velocity = np.concatenate([np.zeros(4), law.deflection])
    damping = law.rebound_damping if damper == 1 else law.bump_damping
    suspension = law.spring * position + damping * velocity
    offset = 0.0
    if stop == -1:
        clearance, stiffness = law.bump_stop
        suspension = suspension + stiffness * position
        offset = stiffness * clearance
    elif stop == 1:
        clearance, stiffness = law.rebound_stop
        suspension = suspension + stiffness * position
        offset = -stiffness * clearance
    tyre_state, tyre_road, tyre_offset = np.zeros(8), 0.0, 0.0
    if contact:
        tyre_state[law.wheel], tyre_road = -law.tire, law.tire
    else:
        tyre_offset = -law.static_tire_load
    return suspension, offset, tyre_state, tyre_road, tyre_offset


@dataclasses.dataclass(frozen=True)
class AxleForces:
    """Forces of both axles at each sample [N, per axle]: suspension (spring + damper + stop), stop alone, tyre beyond static, actuator."""

    suspension: np.ndarray  # (n, 2)
    stop: np.ndarray
    tire: np.ndarray
    actuator: np.ndarray
    contact: np.ndarray     # (n, 2) bool


def _affine_system(vehicle: Vehicle, key: tuple, controller=None):
    """x' = A x + B [u_front, u_rear, 1] in regime ``key`` (the constant term as a third input)."""
    mats = matrices(vehicle)
    mass = np.diag(mats.mass)
    laws = _laws(vehicle)
    force_rows = np.zeros((4, 8))    # generalised forces on q from the state
    road_rows = np.zeros((4, 3))     # from the road and the constant
    actuator_rows = []
    for law, regime in zip(laws, key[:2]):
        suspension, offset, tyre_state, tyre_road, tyre_offset = _axle_rows(law, regime)
        lever = law.lever
        # body: -F_s at the body point (force and moment), wheel: +F_s + F_t
        force_rows[0] -= suspension
        force_rows[1] -= lever * suspension
        force_rows[law.wheel] += suspension + tyre_state
        column = 0 if law.wheel == 2 else 1
        road_rows[0, 2] -= offset
        road_rows[1, 2] -= lever * offset
        road_rows[law.wheel, 2] += offset + tyre_offset
        road_rows[law.wheel, column] += tyre_road
        actuator_rows.append(law.deflection)  # the actuator pushes along the suspension: up on the body point, down on the wheel
    if controller is not None:
        gain, constant = controller.law(vehicle, key[2])  # actuator forces U = gain x + constant (per axle)
        actuators = np.column_stack(actuator_rows)  # (4, 2)
        force_rows += actuators @ gain
        road_rows[:, 2] += actuators @ constant
    state = np.zeros((8, 8))
    state[:4, 4:] = np.eye(4)
    state[4:] = force_rows / mass[:, None]
    state_input = np.zeros((8, 3))
    state_input[4:] = road_rows / mass[:, None]
    return state, state_input


def regimes_of(vehicle: Vehicle, states: np.ndarray, roads: np.ndarray, controller=None) -> dict:
    """The samples of a ride grouped by regime: ``{key: sample indices}``.

    The regime of a sample is set by the signs of its switching functions, so each
    distinct sign pattern is read once (:func:`regime_of` on one of its samples).
    """
    n = states.shape[0]
    values = _switching(vehicle, states, roads, controller)
    if values.size == 0:
        return {regime_of(vehicle, states[0], roads[0], controller): np.arange(n)}
    patterns, inverse = np.unique(values > 0, axis=0, return_inverse=True)
    groups: dict = {}
    for p in range(patterns.shape[0]):
        samples = np.flatnonzero(inverse.ravel() == p)
        key = regime_of(vehicle, states[samples[0]], roads[samples[0]], controller)
        groups[key] = np.concatenate([groups[key], samples]) if key in groups else samples
    return groups


def axle_forces(vehicle: Vehicle, states: np.ndarray, roads: np.ndarray, controller=None) -> AxleForces:
    """The axle forces of a computed ride (states (n, 8), road heights (n, 2)), regime by regime."""
    n = states.shape[0]
    suspension, stop, tyre, actuator = (np.zeros((n, 2)) for _ in range(4))
    contact = np.ones((n, 2), dtype=bool)
    laws = _laws(vehicle)
    for key, samples in regimes_of(vehicle, states, roads, controller).items():
        x = states[samples]
        for side, (law, regime) in enumerate(zip(laws, key[:2])):
            rows = _axle_rows(law, regime)
            suspension[samples, side] = x @ rows[0] + rows[1]
            d, _ = _extension(law, x)
            if regime[1] == -1:
                stop[samples, side] = law.bump_stop[1] * (d + law.bump_stop[0])
            elif regime[1] == 1:
                stop[samples, side] = law.rebound_stop[1] * (d - law.rebound_stop[0])
            tyre[samples, side] = x @ rows[2] + rows[3] * roads[samples, side] + rows[4]
            contact[samples, side] = bool(regime[2])
        if controller is not None:
            gain, constant = controller.law(vehicle, key[2])
            actuator[samples] = x @ gain.T + constant
    return AxleForces(suspension, stop, tyre, actuator, contact)


def rates(vehicle: Vehicle, states: np.ndarray, roads: np.ndarray, controller=None) -> np.ndarray:
    """x' (n, 8) of a computed ride, regime by regime."""
    result = np.empty_like(states)
    inputs = np.column_stack([roads, np.ones(states.shape[0])])
    for key, samples in regimes_of(vehicle, states, roads, controller).items():
        state, state_input = _affine_system(vehicle, key, controller)
        result[samples] = states[samples] @ state.T + inputs[samples] @ state_input.T
    return result


def _switching(vehicle: Vehicle, x: np.ndarray, road: np.ndarray, controller=None) -> np.ndarray:
    """The switching values: the car's own (:class:`_SwitchTable`), then the controller's.

    One state (8,) and its road (2,): (s,); many states (m, 8) and roads (m, 2): (m, s).
    The regime (:func:`regime_of`) is constant while no value changes sign.
    """
    x, road = np.asarray(x), np.asarray(road)
    values = _car(vehicle)[1].values(x, road)
    if controller is None:
        return values
    extra = controller.switching(vehicle, x)
    if not len(extra):
        return values
    return np.concatenate([values, extra]) if x.ndim == 1 else np.column_stack([values, *extra])


class _Regime:
    """One regime's exact solution from a state over any fraction of a step: modal when the modes allow, else expm."""

    def __init__(self, vehicle: Vehicle, key: tuple, controller=None):
        self.state, self.state_input = _affine_system(vehicle, key, controller)
        eigenvalues, vectors = np.linalg.eig(self.state)
        self.modal = np.linalg.cond(vectors) < 1e6 and np.min(np.abs(eigenvalues)) > 1e-9
        if self.modal:
            self.eigenvalues, self.vectors = eigenvalues, vectors
            self.inverse = np.linalg.inv(vectors)
            self.drive = self.inverse @ self.state_input  # (8, 3)
        self._steps: dict = {}
        self._gains: dict = {}

    def advance(self, x: np.ndarray, a: np.ndarray, b: np.ndarray, length: float, cache: bool = False) -> np.ndarray:
        """The state after ``length`` [s] from ``x``, the input going linearly from ``a`` to ``b`` (each [front, rear, 1]).

        ``cache``: keep the step's matrices (for the whole steps, all of one length).
        """
        if length <= 0.0:
            return x
        if cache or not self.modal:
            transition, g1, g2 = self._step(length)
            return transition @ x + g1 @ a + g2 @ (b - a)
        return self.path(x, a, b, length)(1.0)

    def path(self, x: np.ndarray, a: np.ndarray, b: np.ndarray, length: float):
        """``state(fraction)``: :meth:`advance` over ``fraction`` of ``length``, the input on its way from ``a`` to ``b``.

        For locating a switch: the modal coordinates of ``x`` and of the inputs are taken
        once, so each evaluation costs one :func:`foh_gains` and one 8 x 8 product.
        """
        if not self.modal:
            return lambda fraction: self.advance(x, a, a + fraction * (b - a), fraction * length)
        z0, da, db = self.inverse @ x, self.drive @ a, self.drive @ (b - a)

        def state(fraction: float) -> np.ndarray:
            if fraction <= 0.0:
                return x
            mu, g1, g2 = foh_gains(self.eigenvalues, fraction * length)
            return (self.vectors @ (mu * z0 + g1 * da + (fraction * g2) * db)).real

        return state

    def propagate(self, x: np.ndarray, inputs: np.ndarray, step: float) -> np.ndarray:
        """States after each of ``len(inputs) - 1`` whole steps from ``x`` (modal regimes only), vectorised over time.

        ``inputs`` (m + 1, 3): the road samples and the constant 1, linear between samples.
        """
        if inputs.shape[0] <= SHORT_BLOCK + 1:  # a few steps: a loop of 8 x 8 products is cheaper than a filter per mode
            transition, g1, g2 = self._step(step)
            forcing = inputs[:-1] @ (g1 - g2).T + inputs[1:] @ g2.T
            states = np.empty((forcing.shape[0], 8))
            for k in range(forcing.shape[0]):
                x = states[k] = transition @ x + forcing[k]
            return states
        mu, g1, g2 = self._gains.get(step) or self._gains.setdefault(step, foh_gains(self.eigenvalues, step))
        driven = inputs @ self.drive.T  # (m + 1, 8)
        forcing = driven[:-1] * (g1 - g2) + driven[1:] * g2
        return _modal_recursion(mu, self.vectors, forcing, self.inverse @ x)[1:]

    def _step(self, length: float):
        """``Phi, G1, G2`` of a step of ``length``, kept for the 64 lengths first asked for."""
        cached = self._steps.get(length)
        if cached is None:
            cached = self._matrices(length)
            if len(self._steps) < 64:
                self._steps[length] = cached
        return cached

    def _matrices(self, length: float):
        """``Phi, G1, G2`` of one step of ``length`` [s] (:func:`vdm.discrete.discretise_foh`)."""
        if self.modal:
            mu, g1, g2 = foh_gains(self.eigenvalues, length)
            return ((self.vectors * mu) @ self.inverse).real, ((self.vectors * g1) @ self.drive).real, ((self.vectors * g2) @ self.drive).real
        return discretise_foh(self.state, self.state_input, length)


def integrate(vehicle: Vehicle, u: np.ndarray, dt: float, initial: np.ndarray, controller=None) -> np.ndarray:
    """States (n, 8) of the piecewise-affine car over road samples ``u`` (n, 2) every ``dt`` [s] from ``initial``.

    See the module docstring for the method. The road is linear between samples.
    Runs of samples in one regime are propagated at once (the modal recursion of the
    linear path, in blocks that double while the regime holds); the first sample whose
    switching functions change sign is taken again step by step, and within that step
    the change is located on the old regime's exact path (regula falsi, Illinois, on the
    switching value that changed sign).
    """
    regimes: dict = {}

    def regime(key):
        if key not in regimes:
            regimes[key] = _Regime(vehicle, key, controller)
        return regimes[key]

    n = u.shape[0]
    states = np.empty((n, 8))
    states[0] = initial
    x = np.asarray(initial, dtype=float)
    k, block = 0, FIRST_BLOCK
    inputs = np.column_stack([u, np.ones(n)])
    while k < n - 1:
        key = regime_of(vehicle, x, u[k], controller)
        law = regime(key)
        known = None  # what the block scan already knows of the step with the switch
        if law.modal:
            m = min(block, n - 1 - k)
            ahead = law.propagate(x, inputs[k:k + m + 1], dt)  # samples k+1 .. k+m
            begin = _switching(vehicle, x, u[k], controller)
            values = _switching(vehicle, ahead, u[k + 1:k + m + 1], controller)
            flips = np.flatnonzero(np.any((values > 0) != (begin > 0), axis=1)) if begin.size else np.array([], dtype=int)
            stay = m if flips.size == 0 else int(flips[0])
            if stay:
                states[k + 1:k + stay + 1] = ahead[:stay]
                x, k, begin = ahead[stay - 1], k + stay, values[stay - 1]
            if flips.size == 0:
                block *= 2
                continue
            block = FIRST_BLOCK
            if stay:
                key = regime_of(vehicle, x, u[k], controller)
            if regime(key) is law:
                known = (ahead[stay], begin, values[stay])  # the old regime's whole step and its switching values
        x = _one_step(vehicle, controller, regime, x, u[k], u[k + 1], dt, known)  # the step with the switch
        states[k + 1] = x
        k += 1
    return states


FIRST_BLOCK = 8
"""Samples propagated at once after a regime change; doubled while the regime holds."""

SHORT_BLOCK = 64
"""Blocks of up to this many steps are stepped with the step's matrices; longer ones by the modal filters."""


def _one_step(vehicle, controller, regime, x, u0, u1, dt, known=None) -> np.ndarray:
    """One step from road sample ``u0`` to ``u1``, switching regime where the path crosses a switching surface.

    ``known``: ``(end state, switching values at the start, at the end)`` of the whole step in
    the regime at its start, when the caller has them already.
    """
    start = 0.0  # fraction of the step done
    for _ in range(16):  # at most this many regime changes in one step
        road = _lerp(u0, u1, start)
        key = regime_of(vehicle, x, road, controller)
        law = regime(key)
        a, b = np.append(road, 1.0), np.append(u1, 1.0)
        length = (1.0 - start) * dt
        if start == 0.0 and known is not None:
            candidate, begin, end = known
        else:
            candidate = law.advance(x, a, b, length, cache=start == 0.0)
            begin, end = None, None
        if regime_of(vehicle, candidate, u1, controller) == key:
            return candidate
        path = law.path(x, a, b, length)
        fraction = _first_switch(vehicle, controller, key, path, road, u1, begin, end)
        part = max(fraction, SWITCH_TOLERANCE)
        x = path(part)
        start += part * (1.0 - start)
        if start >= 1.0 - SWITCH_TOLERANCE:
            break
    return x


def _lerp(u0, u1, fraction):
    return u0 + fraction * (u1 - u0)


def _first_switch(vehicle, controller, key, path, road0, road1, begin=None, end=None) -> float:
    """Fraction of the step at which ``path`` (:meth:`_Regime.path`) first crosses a switching surface (just past it).

    :func:`_past_root` on each switching value that changed sign over the step, to about
    :data:`SWITCH_TOLERANCE`; the earliest root wins. The car's own values are affine in
    the state (:class:`_SwitchTable`): each evaluation takes one row of it.
    """
    table = _car(vehicle)[1]
    own = table.constant.size

    def value(fraction: float, i: int) -> float:
        moved, road = path(fraction), _lerp(road0, road1, fraction)
        if i < own:
            return float(table.state[i] @ moved + table.road[i] @ road + table.constant[i])
        return float(_switching(vehicle, moved, road, controller)[i])

    if begin is None:
        begin, end = _switching(vehicle, path(0.0), road0, controller), _switching(vehicle, path(1.0), road1, controller)
    changed = np.flatnonzero(np.sign(begin) != np.sign(end))
    if changed.size == 0:
        # the regime left and came back within the step: bisect on the regime itself
        return _bisect_regime(vehicle, controller, key, path, road0, road1)
    earliest = 1.0
    for i in changed:
        earliest = min(earliest, _past_root(lambda fraction: value(fraction, int(i)), float(begin[i]), float(end[i])))
    return earliest


def _past_root(function, at_start: float, at_end: float) -> float:
    """A fraction just past the root of ``function`` on [0, 1] (within :data:`SWITCH_TOLERANCE`, on the end's side).

    The Illinois variant of regula falsi from the values at both ends (known already, so
    its first estimate costs one evaluation): superlinear on the smooth switching values
    of one step, usually three or four evaluations, and it keeps the root bracketed.
    """
    low, high, f_low, f_high, kept = 0.0, 1.0, at_start, at_end, 0
    for _ in range(MAX_BISECTION_STEPS + 20):
        if high - low < SWITCH_TOLERANCE:
            break
        guess = (low * f_high - high * f_low) / (f_high - f_low)
        if not low < guess < high:
            guess = 0.5 * (low + high)
        value = function(guess)
        if value == 0.0:
            return min(1.0, guess + SWITCH_TOLERANCE)
        if (value > 0) == (f_high > 0):
            high, f_high = guess, value
            if kept == -1:
                f_low *= 0.5  # the low end was kept twice: halve its value (Illinois)
            kept = -1
        else:
            low, f_low = guess, value
            if kept == 1:
                f_high *= 0.5
            kept = 1
        if abs(value) <= SWITCH_TOLERANCE * (abs(at_start) + abs(at_end)):  # within about the tolerance of the root
            return guess if (value > 0) == (at_end > 0) else min(1.0, guess + SWITCH_TOLERANCE)
    return high


def _bisect_regime(vehicle, controller, key, path, road0, road1) -> float:
    low, high = 0.0, 1.0
    for _ in range(MAX_BISECTION_STEPS):
        middle = 0.5 * (low + high)
        if regime_of(vehicle, path(middle), _lerp(road0, road1, middle), controller) == key:
            low = middle
        else:
            high = middle
        if high - low < SWITCH_TOLERANCE:
            break
    return high
