"""Behaviour shared by the result objects of every flow configuration."""

from __future__ import annotations

from typing import ClassVar

import numpy as np


class ProfileArrays:
    """Mixin for frozen result dataclasses: read-only profile arrays, by name.

    Subclasses list their array fields in ``PROFILE_FIELDS`` (``"y"`` first).
    """

    PROFILE_FIELDS: ClassVar[tuple[str, ...]] = ()

    def __post_init__(self) -> None:
        for name in self.PROFILE_FIELDS:
            getattr(self, name).setflags(write=False)

    def profiles(self) -> dict[str, np.ndarray]:
        """The profile arrays by name (``y`` first), e.g. for a table or a CSV file."""
        return {name: getattr(self, name) for name in self.PROFILE_FIELDS}
