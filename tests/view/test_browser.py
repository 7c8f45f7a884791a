"""The page in a real browser: headless Debian Chromium driven by selenium.

Skipped, with the reason, when selenium, ``/usr/bin/chromium`` or ``/usr/bin/chromedriver`` is
missing (``.ci/run`` installs them with apt-get when it can).
"""

from __future__ import annotations

import shutil
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from romap.io import read_map
from romap.labels import Label
from romap.view import backup_path
from tests.view.conftest import Running

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--window-size=1000,700")

webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")


@pytest.fixture
def browser() -> Iterator[object]:
    for name, path in (("chromium", CHROMIUM), ("chromedriver", CHROMEDRIVER)):
        if not Path(path).is_file():
            pytest.skip(f"{name} not found at {path} (apt-get install chromium chromium-driver)")
    from selenium.webdriver.chrome.service import Service  # noqa: PLC0415

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in FLAGS:
        options.add_argument(flag)
    profile = tempfile.mkdtemp(prefix="romap-chromium-")
    options.add_argument(f"--user-data-dir={profile}")
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def wait_for(driver: object, script: str, timeout: float = 20.0) -> object:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = driver.execute_script(script)  # type: ignore[attr-defined]
        if value:
            return value
        time.sleep(0.1)
    pytest.fail(f"timed out waiting for: {script}")
    return None


def click_at(driver: object, x: float, y: float) -> None:
    """A real mouse click at page coordinates (x, y)."""
    from selenium.webdriver.common.actions.action_builder import ActionBuilder  # noqa: PLC0415

    actions = ActionBuilder(driver)
    actions.pointer_action.move_to_location(round(x), round(y))
    actions.pointer_action.click()
    actions.perform()


def test_select_label_save(viewer: Running, browser: object, tmp_path: Path) -> None:
    from selenium.webdriver.common.by import By  # noqa: PLC0415
    from selenium.webdriver.common.keys import Keys  # noqa: PLC0415

    driver = browser
    driver.get(viewer.server.url)  # type: ignore[attr-defined]
    wait_for(driver, "return window.romap && window.romap.ready")
    target = "3"
    x, y = driver.execute_script(f"return window.romap.screenOf({target!r})")  # type: ignore
    click_at(driver, x, y)
    selected = driver.execute_script("return Array.from(window.romap.state.selected)")  # type: ignore
    assert selected == [target]
    body = driver.find_element(By.TAG_NAME, "body")  # type: ignore[attr-defined]
    body.send_keys("d")
    body.send_keys("w")
    body.send_keys(Keys.CONTROL, "z")  # undo back to D
    body.send_keys(Keys.CONTROL, "s")
    status = wait_for(driver, "const s = document.getElementById('status');"
                      "return s.className ? s.textContent : ''")
    assert str(status).startswith("saved"), status
    saved = read_map(viewer.path)
    index = saved.ids.index(target)
    assert saved.true_labels[index] == Label.DOOR
    assert int(np.sum(saved.true_labels >= 0)) == 1
    assert backup_path(viewer.path).is_file()

    shot = tmp_path / "viewer.png"
    driver.save_screenshot(str(shot))  # type: ignore[attr-defined]
    from matplotlib.image import imread  # noqa: PLC0415

    pixels = imread(shot)[..., :3]
    canvas = driver.find_element(By.ID, "map").rect  # type: ignore[attr-defined]
    area = pixels[int(canvas["y"]): int(canvas["y"] + canvas["height"]),
                  int(canvas["x"]): int(canvas["x"] + canvas["width"])]
    drawn = np.any(area < 0.9, axis=-1)
    red = (area[..., 0] > 0.6) & (area[..., 1] < 0.4) & (area[..., 2] < 0.4)
    assert drawn.mean() > 0.002, "the map canvas looks empty"
    assert red.sum() > 20, "no Door (red) segment drawn"

    # box select: Shift+drag over the whole canvas selects every segment; Space: next suggestion
    from selenium.webdriver.common.action_chains import ActionChains  # noqa: PLC0415

    element = driver.find_element(By.ID, "map")  # type: ignore[attr-defined]
    w, h = canvas["width"], canvas["height"]
    (ActionChains(driver).key_down(Keys.SHIFT)
     .move_to_element_with_offset(element, -w / 2 + 2, -h / 2 + 2).click_and_hold()
     .move_to_element_with_offset(element, w / 2 - 2, h / 2 - 2).release()
     .key_up(Keys.SHIFT).perform())
    count = driver.execute_script("return window.romap.state.selected.size")  # type: ignore
    assert count == len(saved)
    body.send_keys(" ")
    first = driver.execute_script(  # type: ignore[attr-defined]
        "const d = window.romap.state.doc, t = window.romap.state.truth;"
        "return d.suggestions.find(id => !t[id]);")
    assert driver.execute_script("return Array.from(window.romap.state.selected)") == [first]
    body.send_keys(" ")
    second = driver.execute_script(  # type: ignore[attr-defined]
        "const d = window.romap.state.doc, t = window.romap.state.truth;"
        "return d.suggestions.filter(id => !t[id])[1];")
    assert driver.execute_script("return Array.from(window.romap.state.selected)") == [second]


def test_server_error_shows_in_page(viewer: Running, browser: object) -> None:
    driver = browser
    driver.get(viewer.server.url)  # type: ignore[attr-defined]
    wait_for(driver, "return window.romap && window.romap.ready")
    viewer.path.write_text(viewer.path.read_text() + " ")  # changed on disk meanwhile
    driver.execute_script(  # type: ignore[attr-defined]
        "window.romap.state.selected = new Set(['0']);"
        "window.dispatchEvent(new KeyboardEvent('keydown', {key: 'o'}));"
        "document.getElementById('save').click();")
    status = wait_for(driver, "const s = document.getElementById('status');"
                      "return s.className === 'error' ? s.textContent : ''")
    assert "changed on disk" in str(status)
    assert "romap view: error: 409" in viewer.log.getvalue()
