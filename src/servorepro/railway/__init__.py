"""Railway H-infinity active suspension (004, Tanifuji & Nagae 1996).

Submodules: :mod:`.plant` (3-DOF half vehicle, eq 5, and its second-order model),
:mod:`.weights` (Table 1 types, weights, generalised plant eqs 6-9), :mod:`.design`
(H-infinity designs through :mod:`servorepro.hinf`, LQG, discretisation) and
:mod:`.analysis` (closed loops, ``alpha_Km``/``alpha_cm``, frequency responses, mass
variation, sampled-data loops, zeros of discrete controllers).
"""

from .analysis import (
    ChannelZeros,
    SampledLoop,
    band_mean_db,
    channel_zeros,
    closed_loop,
    controller_alpha,
    displacement_responses,
    frequency_response,
    mass_sweep,
    min_stable_level,
    open_loop,
    sampled_closed_loop,
    sampled_loop,
    sampled_response,
    spectral_abscissa,
    spectral_radius,
    stability_range,
    tustin_to_s,
)
from .design import HinfDesign, LQGTuning, design_hinf, discretize, lqg_controller
from .levels import DesignFamily, FamilyDesign, bracketed_level, check_level, family_key
from .plant import (
    STATE_NAMES,
    VehicleParameters,
    open_loop_modes,
    second_order_model,
    state_space_plant,
)
from .weights import CONTROLLER_TYPES, MEASUREMENTS, Weights, controller_type, generalized_plant

__all__ = [
    "CONTROLLER_TYPES", "MEASUREMENTS", "STATE_NAMES", "ChannelZeros", "DesignFamily",
    "FamilyDesign", "HinfDesign", "LQGTuning", "SampledLoop", "VehicleParameters", "Weights",
    "band_mean_db", "bracketed_level", "channel_zeros", "check_level", "closed_loop",
    "controller_alpha", "controller_type", "design_hinf", "discretize",
    "displacement_responses", "family_key", "frequency_response", "generalized_plant",
    "lqg_controller", "mass_sweep", "min_stable_level", "open_loop", "open_loop_modes",
    "sampled_closed_loop", "sampled_loop", "sampled_response", "second_order_model",
    "spectral_abscissa", "spectral_radius", "stability_range", "state_space_plant",
    "tustin_to_s",
]
