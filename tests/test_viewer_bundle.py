"""The committed viewer bundle (swivel/viewer/static) is what viewer/ builds to, and it is shipped and referenced.

``make viewer`` (npm ci + viewer/build.mjs) writes BUILD.json with the SHA-256 of every input (viewer/src,
package.json, package-lock.json, build.mjs) and output. Without running node: an input edited since the last
build, or an output edited by hand, fails here; so does a page referencing an asset that is not shipped.
"""

from __future__ import annotations

import hashlib
import json
import re
import tomllib
from pathlib import Path

import pytest

from swivel.viewer import STATIC

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "viewer"
MANIFEST = json.loads((STATIC / "BUILD.json").read_text())


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_bundle_was_built_from_the_current_sources():
    inputs = sorted(
        [p.relative_to(SOURCE).as_posix() for p in (SOURCE / "src").rglob("*") if p.is_file()]
        + ["build.mjs", "package-lock.json", "package.json"]
    )
    assert sorted(MANIFEST["inputs"]) == inputs, "viewer/ has files the bundle was not built from: run make viewer"
    stale = [name for name in inputs if sha256(SOURCE / name) != MANIFEST["inputs"][name]]
    assert not stale, f"changed since the bundle was built (run make viewer): {stale}"


def test_bundle_files_are_the_built_ones():
    shipped = sorted(
        p.relative_to(STATIC).as_posix() for p in STATIC.rglob("*") if p.is_file() and p.name != "BUILD.json"
    )
    assert shipped == sorted(MANIFEST["outputs"])
    edited = [name for name in shipped if sha256(STATIC / name) != MANIFEST["outputs"][name]]
    assert not edited, f"edited after the build: {edited}"


def test_versions_come_from_the_lock_file():
    lock = json.loads((SOURCE / "package-lock.json").read_text())["packages"]
    for name, version in MANIFEST["versions"].items():
        assert lock[f"node_modules/{name}"]["version"] == version


@pytest.mark.parametrize("page", ["index.html", "key.html"])
def test_pages_reference_only_shipped_local_files(page):
    text = (STATIC / page).read_text()
    assert "http://" not in text and "https://" not in text
    for url in re.findall(r'(?:src|href)="([^"]+)"', text):
        if url == "{{base}}" or url == "docs":
            continue
        assert not re.match(r"^[a-z]+:|^//", url), url
        folder, name = url.split("/assets/")
        assert (STATIC / ("docs" if folder == "docs" else "") / name).is_file(), url


def test_static_files_are_package_data():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    patterns = config["tool"]["setuptools"]["package-data"]["swivel.viewer"]
    package = STATIC.parent
    covered = {p for pattern in patterns for p in package.glob(pattern) if p.is_file()}
    assert {p for p in STATIC.rglob("*") if p.is_file()} <= covered
