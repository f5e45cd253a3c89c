"""Levitation at rest: the share of the rotor's weight each magnetic bearing carries.

A controller with integral action holds each AMB's station at the centre of its gap at
rest, whatever the load, so statically every ``magnetic_bearing`` axis is a point
constraint ``v_a q = 0`` on its station.  With the rotor's stiffness ``K`` (shaft and
bearings, at rest) and gravity along -y on the shaft and disks, ``f = -g M e_y`` (a
housing's own weight is left to its mount, as in the bearing loads)::

    [ K   V^T ] [ q ]   [ f ]
    [ V   0   ] [ l ] = [ 0 ]        the AMB forces on their stations: F = -l

At the centre ``x = 0`` the bias-linearized force is ``F = ki ic``, so the static control
current is ``ic = F / ki`` and the load margin is the linear capacity ``ki min(i_max -
i0, i0)`` less ``|F|`` (:mod:`actuators.magnetic_bearing`).  A controller without integral
action (a PD) carries the weight off centre instead: :func:`controller_offsets` solves the
closed loop at ``s = 0`` for each AMB station's displacement ``x``, whose current is then
``(F - ks x) / ki`` (a rigid rotor on two AMBs: ``x = -m g / (2 k_eq)``).
"""
from __future__ import annotations

import numpy as np

from ..fe.banded import band_to_sparse
from .api617 import GRAVITY, _shaft_y

AMB_TYPE = "magnetic_bearing"


def amb_static_loads(plant) -> dict | None:
    """Per AMB axis, ``{load_n, static_current_a, capacity_n, margin_n}``; ``{}`` without
    AMBs, ``None`` when bearings and AMBs together do not hold the rotor at rest.

    ``load_n`` is the force the AMB exerts on its station along its line of action (the
    weight share for an upward axis); ``capacity_n`` and ``margin_n`` are None without a
    ``current_limit_a``.
    """
    from scipy.sparse import bmat, csc_matrix
    from scipy.sparse.linalg import splu

    ambs = [a for a in plant.actuators if getattr(a.model, "type_name", "") == AMB_TYPE]
    if not ambs:
        return {}
    M = band_to_sparse(plant.mats.M, plant.mats.bw)
    K = band_to_sparse(plant.mats.stiffness_damping_at(0.0)[0], plant.mats.bw)
    # constraint rows at the stiffness's scale keep the saddle-point system well conditioned
    scale_k = float(np.max(np.abs(K.diagonal()), initial=0.0)) or 1.0
    V = csc_matrix(scale_k * np.array([a.motion for a in ambs]))
    f = -GRAVITY * (M @ _shaft_y(plant))
    kkt = bmat([[K, V.T], [V, None]], format="csc")
    rhs = np.concatenate([f, np.zeros(len(ambs))])
    try:
        z = splu(kkt).solve(rhs)
    except RuntimeError:     # "exactly singular": the rotor is free to move at rest
        return None
    scale = np.abs(kkt) @ np.abs(z) + np.abs(rhs)
    if not np.all(np.isfinite(z)) or np.max(np.abs(kkt @ z - rhs) / np.maximum(scale, 1e-300)) > 1e-8:
        return None
    forces = -scale_k * z[plant.n_free:]
    out = {}
    for a, force in zip(ambs, forces + 0.0):      # + 0.0: no "-0" for an unloaded axis
        cap = a.model.load_capacity()
        capacity = None if cap is None else cap["linear_n"]
        out[a.name] = {"load_n": float(force), "static_current_a": float(force / a.model.ki),
                       "capacity_n": capacity,
                       "margin_n": None if capacity is None else float(capacity - abs(force))}
    return out


def controller_offsets(plant) -> dict | None:
    """Per AMB axis, ``{offset_m, current_a, room_m}`` at rest under the rig's own controller (the
    closed loop at ``s = 0``, gravity along -y): the station's displacement along the line
    of action and the control current, ``gain u`` for the static command ``u``; ``room_m`` the
    touchdown clearance (or the air gap) the offset must stay within (None if unknown).  None
    without a controller, or when the controller has integral action (a pole at ``s = 0``:
    no offset, the currents of :func:`amb_static_loads`)."""
    from ..plant.frequency import controller_on_actuators, solve

    ctrl = plant.controller
    if not plant.closed or ctrl is None or ctrl.sampled or not plant.sensors:
        return None
    ambs = [i for i, a in enumerate(plant.actuators) if getattr(a.model, "type_name", "") == AMB_TYPE]
    if not ambs:
        return None
    if ctrl.n_states and np.min(np.abs(np.linalg.eigvals(ctrl.A))) <= 1e-12 * max(1.0, np.max(np.abs(ctrl.A))):
        return None
    M = band_to_sparse(plant.mats.M, plant.mats.bw)
    f = -GRAVITY * (M @ _shaft_y(plant))
    _, _, sens, motions = solve(plant, 0.0, [0.0], f[:, None].astype(complex), [[1.0]], np.zeros((0, plant.n_free)))
    S = np.array([x.response(np.array([0j])) for x in plant.sensors]).T           # (1, ns)
    K = controller_on_actuators(plant, ctrl.response(np.array([0j])))            # (1, na, ns)
    command = -(K @ (S[:, :, None] * sens))[0, :, 0].real
    x = motions[0, :, 0].real
    if not (np.all(np.isfinite(command)) and np.all(np.isfinite(x))):
        return None
    out = {}
    for i in ambs:
        model = plant.actuators[i].model
        # the linearized force law holds within the gap; the touchdown clearance is nearer still
        room = model.clearance if model.clearance is not None else (model.geometry or {}).get("gap")
        out[plant.actuators[i].name] = {"offset_m": float(x[i]) + 0.0,
                                        "current_a": float(model.amplifier_gain * command[i]) + 0.0,
                                        "room_m": None if room is None else float(room)}
    return out
