"""The moving load model (thesis section 2.2.1, Fig. 2.1): point loads moving together along the rail."""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import ScenarioError, check

__all__ = ["MovingLoad"]


@dataclass(frozen=True, slots=True, kw_only=True)
class MovingLoad:
    """One point load, or a group of loads moving together.

    Parameters
    ----------
    load : float
        F [N], > 0 downwards: a single load at the origin of the moving frame. Thesis Fig. 3.2: 1 kN.
    loads : tuple of float or None
        Several loads [N] instead of ``load``, at ``offsets`` [m] (positive ahead) from the origin.
    offsets : tuple of float or None
        Positions of ``loads`` in the moving frame [m].
    """

    model: str = "moving_load"
    load: float = 1.0e3
    loads: tuple[float, ...] | None = None
    offsets: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        check(self, "load", unit="N", gt=0.0, le=1.0e7)
        if (self.loads is None) != (self.offsets is None):
            raise ScenarioError("MovingLoad.loads and offsets go together: give both or neither",
                                key="loads", detail="and offsets go together: give both or neither")
        if self.loads is not None:
            if len(self.loads) == 0 or len(self.loads) != len(self.offsets):
                raise ScenarioError(
                    f"MovingLoad.loads has {len(self.loads)} values and offsets {len(self.offsets)}: "
                    "one offset per load, at least one load",
                    key="loads", detail=f"has {len(self.loads)} values and offsets {len(self.offsets)}: "
                    "one offset per load, at least one load",
                )
            for i, f in enumerate(self.loads):
                check(None, f"loads[{i}]", value=f, unit="N", gt=0.0, le=1.0e7)
            for i, x in enumerate(self.offsets):
                check(None, f"offsets[{i}]", value=x, unit="m", ge=-1.0e3, le=1.0e3)

    @property
    def forces(self) -> tuple[float, ...]:
        """The loads [N], downwards."""
        return (self.load,) if self.loads is None else tuple(self.loads)

    @property
    def positions(self) -> tuple[float, ...]:
        """Their positions in the moving frame [m]."""
        return (0.0,) if self.offsets is None else tuple(self.offsets)

    @classmethod
    def preset(cls, name: str) -> MovingLoad:
        """``thesis_fig_3_2``: the 1 kN load of thesis Fig. 3.2."""
        if name in ("thesis_fig_3_2", "default"):
            return cls()
        raise ScenarioError(f"preset = {name!r}: moving_load presets are 'thesis_fig_3_2'",
                            key="preset", detail=f"= {name!r}: moving_load presets are 'thesis_fig_3_2'")
