"""Schema of a wheel-rail contact study: profiles, track and wheelset set-up, load and materials."""

from __future__ import annotations

from pydantic import Field, model_validator

from raildyn.params.schema import Quantity, register_schema
from raildyn.params.schemas.blocks import WheelRailProfiles

__all__ = ["WheelRailContactParams"]


@register_schema("wheel_rail_contact")
class WheelRailContactParams(WheelRailProfiles):
    """Wheel and rail profiles on a track (Manchester Contact Benchmark set-up) with a wheel load and friction:
    the shared :class:`~raildyn.params.schemas.blocks.WheelRailProfiles` (``wheel_profile``, ``rail_profile``,
    ``gauge``, ``friction``, ``young``, ``poisson``; the old keys ``wheel``, ``rail``, ``mu`` are still read, with a
    DeprecationWarning). Heights: ``gauge_height`` below the top of rail; the wheel profile's z = 0 is at
    ``nominal_radius`` below the axle."""

    RENAMED = {"wheel": "wheel_profile", "rail": "rail_profile", "mu": "friction"}

    file_inclination: float = Field(ge=-0.2, le=0.2, description="rail cant contained in the rail file (tan)")
    inclinations: list[float] = Field(description="rail cants to study (tan), e.g. [0.025, 0.05]")
    gauge_height: Quantity("m", ge=0, le=0.05, doc="depth of the gauge point below the top of rail")
    flange_back: Quantity("m", gt=0.4, lt=2.0, doc="distance between the wheels' inner faces")
    wheel_origin: Quantity("m", ge=-0.2, le=0.2, doc="flange back to wheel profile origin (tape circle)")
    nominal_radius: Quantity("m", gt=0.1, lt=1.5, doc="rolling radius at the wheel profile's z = 0")
    y_max: Quantity("m", gt=0, le=0.05, doc="contact table range +-y_max")
    y_step: Quantity("m", gt=0, le=0.005, doc="contact table step")
    wheel_load: Quantity("N", gt=0, doc="vertical load on one wheel")
    amplitudes: list[Quantity("m", gt=0, doc="wheelset amplitude")] = Field(
        description="amplitudes at which the equivalent conicity is reported")

    @model_validator(mode="after")
    def _friction(self):
        if not self.friction > 0:
            raise ValueError(f"friction must be > 0 for the creep curves of the contact study, got {self.friction:g}")
        return self
