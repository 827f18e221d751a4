"""The committed viewer bundle (swivel/viewer/static) is what viewer/ builds to, and it is shipped and referenced.

``make viewer`` (npm ci + viewer/build.mjs) writes BUILD.json with the SHA-256 of every input (viewer/src,
package.json, package-lock.json, build.mjs, .nvmrc, .npmrc) and output. Without running node: an input edited
since the last build, or an output edited by hand, fails here; so does a page referencing an asset that is not
shipped. With node: the bundle is rebuilt into a temporary folder (``npm ci`` first when viewer/node_modules does
not hold the locked versions) and must equal the committed one byte for byte (``make viewer-check`` does the same).
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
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
        + ["build.mjs", "package-lock.json", "package.json", ".nvmrc", ".npmrc"]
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


def _installed_as_locked() -> bool:
    """Whether viewer/node_modules holds exactly the locked packages (npm writes its own record of them)."""
    record = SOURCE / "node_modules" / ".package-lock.json"
    if not record.is_file():
        return False
    locked = {name: e for name, e in json.loads((SOURCE / "package-lock.json").read_text())["packages"].items() if name}
    installed = json.loads(record.read_text())["packages"]
    required = all(name in installed for name, entry in locked.items() if not entry.get("optional"))
    same = all(entry.get("version") == locked.get(name, {}).get("version") for name, entry in installed.items())
    return required and same


def test_node_matches_the_recorded_version():
    package = json.loads((SOURCE / "package.json").read_text())
    assert package["engines"]["node"] and package["engines"]["npm"], "package.json records no engines"
    assert (SOURCE / ".npmrc").read_text().strip() == "engine-strict=true"  # npm ci refuses other engines
    wanted = (SOURCE / ".nvmrc").read_text().strip()
    assert re.fullmatch(r"\d+\.\d+\.\d+", wanted), wanted
    if shutil.which("node") is None:
        pytest.skip("node is not installed: only the recorded versions are checked")
    found = subprocess.run(["node", "--version"], capture_output=True, text=True, check=True).stdout.strip()
    assert found.lstrip("v").split(".")[0] == wanted.split(".")[0], f"node {found}; viewer/.nvmrc says {wanted}"


@pytest.mark.skipif(
    shutil.which("node") is None or shutil.which("npm") is None,
    reason="node and npm are not installed: the rebuild cannot run (the hash checks above still do)",
)
def test_a_rebuild_gives_the_committed_bundle_byte_for_byte(tmp_path):
    if not _installed_as_locked():
        subprocess.run(["npm", "ci", "--no-audit", "--no-fund"], cwd=SOURCE, check=True, timeout=900)
    out = tmp_path / "static"
    subprocess.run(["node", "build.mjs", "--out", str(out)], cwd=SOURCE, check=True, timeout=600, capture_output=True)
    built = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    committed = sorted(p.relative_to(STATIC).as_posix() for p in STATIC.rglob("*") if p.is_file())
    assert built == committed
    differ = [name for name in built if (out / name).read_bytes() != (STATIC / name).read_bytes()]
    assert not differ, f"the committed bundle is not what make viewer builds (run make viewer): {differ}"
