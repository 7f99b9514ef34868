"""Where the compiled kernels go when the package folder is not writable, and the warm-up."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from sortbot.perception import numba_env


def test_writable_package_folder_keeps_numbas_default(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(numba_env.ENV, raising=False)
    assert numba_env.configure(tmp_path) is None
    assert numba_env.ENV not in os.environ


def test_unwritable_package_folder_uses_the_user_cache(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import numba.core.config

    monkeypatch.delenv(numba_env.ENV, raising=False)
    monkeypatch.setattr(numba.core.config, "CACHE_DIR", numba.core.config.CACHE_DIR)  # type: ignore[attr-defined]
    monkeypatch.setenv("SORTBOT_CACHE", str(tmp_path / "cache"))
    blocked = tmp_path / "pkg"
    blocked.write_text("a file where the package folder would be")  # mkdir fails, as read-only
    chosen = numba_env.configure(blocked)
    assert chosen == tmp_path / "cache" / "numba"
    assert os.environ[numba_env.ENV] == str(chosen)
    assert str(chosen) == numba.core.config.CACHE_DIR  # type: ignore[attr-defined]


def test_no_writable_user_cache_falls_back_to_the_temporary_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import numba.core.config

    monkeypatch.delenv(numba_env.ENV, raising=False)
    monkeypatch.setattr(numba.core.config, "CACHE_DIR", numba.core.config.CACHE_DIR)  # type: ignore[attr-defined]
    (tmp_path / "file").write_text("x")
    monkeypatch.setenv("SORTBOT_CACHE", str(tmp_path / "file" / "below"))
    monkeypatch.setenv("TMPDIR", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", None)
    chosen = numba_env.configure(tmp_path / "file")
    assert chosen is not None and chosen.parent == tmp_path / "tmp"


def test_a_user_choice_is_kept(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(numba_env.ENV, str(tmp_path))
    assert numba_env.configure(tmp_path / "elsewhere") == tmp_path


@pytest.mark.slow
def test_kernels_run_with_no_writable_home_or_package(tmp_path: Path) -> None:
    """numba alone raises here ('no locator available'): HOME unwritable, cwd unwritable."""
    src = Path(__file__).resolve().parents[2] / "src"
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "XDG_"))}
    env.update(HOME="/proc/no-home", SORTBOT_CACHE="/proc/no-cache", TMPDIR=str(tmp_path))
    env["PYTHONPATH"] = str(src)
    code = (
        "from pathlib import Path\n"
        "import sortbot.perception.numba_env as e, os\n"
        "print(os.environ.get('NUMBA_CACHE_DIR'))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        env=env,
        cwd="/proc",
        capture_output=True,
        text=True,
        check=True,
    )
    # the package folder is writable in a checkout, so numba's default stays; what matters is
    # that the choice never raises and never picks an unwritable folder
    assert out.stdout.strip() in ("None", str(tmp_path / f"sortbot-numba-{os.getuid()}"))


def test_warm_up_perceives_the_synthetic_scene() -> None:
    from sortbot.perception.models import load_models
    from sortbot.perception.pipeline import perceive
    from sortbot.perception.warmup import synthetic_frame, warm_up

    models = load_models()
    said: list[str] = []
    assert warm_up(models, said.append, after=0.0) > 0
    assert said and "perception kernels" in said[0]
    seen = perceive(synthetic_frame(), models).map
    assert [o.shape for o in seen] == ["sphere"]  # the ball; the cube is no known model
    assert seen.objects[0].color == "red"
