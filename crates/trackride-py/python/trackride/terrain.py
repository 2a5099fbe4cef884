"""Terrain roughness spectra (thesis §3, Table 3.2; ISO 8608) and profiles synthesized from them."""

from __future__ import annotations

from typing import List, Optional, Tuple, Union

from . import _native
from ._native import Spectrum
from ._results import Profile

__all__ = ["names", "spectrum", "synthesize", "Spectrum"]


def names() -> List[str]:
    """The built-in spectra's names."""
    return list(_native.terrain_names())


def spectrum(name: str, roughness_scale: float = 1.0) -> Spectrum:
    """A spectrum by built-in name or CSV path (spatial frequency cycles/m, PSD m³), its
    roughness coefficient multiplied by ``roughness_scale``."""
    return _native.spectrum(name, roughness_scale)


def synthesize(terrain: Union[str, Spectrum], *, length: float = 500.0, spacing: float = 0.05, seed: int = 1,
               band: Optional[Tuple[float, float]] = None) -> Profile:
    """A random profile of ``length`` m, points every ``spacing`` m, synthesized from the
    spectrum with ``seed`` over ``band`` (cycles/m; default the whole resolvable band)."""
    return Profile._from(_native.synthesize(terrain, length=length, spacing=spacing, seed=seed, band=band))
