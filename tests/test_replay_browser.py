"""replay.html opens in a real browser: headless Chromium draws the robot (not a blank canvas)."""

import shutil
import subprocess

import matplotlib.image as mpimg
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario

pytestmark = [pytest.mark.browser, pytest.mark.physics]

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (.ci/run installs Debian's chromium)")
def test_replay_renders_the_robot_in_headless_chromium(tmp_path):
    """A 1 s stand replay, loaded from file:// with no network: the screenshot shows the robot.

    The robot's brown links (diffuse 0.7, 0.5, 0.5) are the only red-dominant surfaces of the
    scene (grey sky, white floor): we count pixels with red > green + 30 and red > blue + 30.
    Measured: ~7000 of 480 000 at 800x600; a blank or failed page has none.
    """
    out = tmp_path / "stand"
    run_scenario(load_scenario("stand", ["duration=1.0"]), out, progress=False)
    shot = tmp_path / "shot.png"
    profile = tmp_path / "profile"
    profile.mkdir()
    # --timeout (wait, then shoot) rather than --virtual-time-budget: with Meshcat's animation
    # loop the virtual-time budget sometimes never ends (measured: 1 hang in 5 runs). A hung
    # browser is retried with a fresh profile, up to three times.
    for attempt in range(3):
        attempt_profile = profile / str(attempt)
        cmd = [
            CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
            "--no-first-run", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--disable-dev-shm-usage", f"--user-data-dir={attempt_profile}",
            "--window-size=800,600", "--timeout=6000", f"--screenshot={shot}",
            (out / "replay.html").as_uri(),
        ]
        try:
            subprocess.run(cmd, check=True, timeout=60, capture_output=True)
            break
        except subprocess.TimeoutExpired:
            continue
    assert shot.is_file(), "Chromium hung three times"
    image = (mpimg.imread(shot)[:, :, :3] * 255).astype(int)
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    robot_pixels = int(((r > g + 30) & (r > b + 30) & (r > 110)).sum())
    assert image.std() > 10, "blank canvas"
    assert robot_pixels > 1000, f"the robot is not drawn ({robot_pixels} robot-coloured pixels)"
