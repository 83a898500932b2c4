from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture
def lwr_urdf() -> str:
    return str(ROOT / "configs/robots/kuka_lwr.urdf")


@pytest.fixture
def reach_yaml() -> str:
    return str(ROOT / "configs/problems/lwr_reach.yaml")
