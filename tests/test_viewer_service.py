"""The viewer's and the manual's routes on the live server: pages, assets, only local URLs, and the API keys.

With SWIVEL_API_KEYS set, /viewer answers 401 with a key prompt; the prompt's cookie or a Bearer header opens
it, and the page's own API calls carry the key (checked in a real browser at the end). /docs stays open.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from urllib.parse import quote

import httpx
import pytest
from conftest import Server
from playwright import sync_api
from test_viewer_browser import Browser, idle

from swivel.viewer import STATIC

KEY = "viewer-key-1"


@pytest.fixture(scope="module")
def keyed() -> Iterator[Server]:
    running = Server(SWIVEL_API_KEYS=f"{KEY}, other-key")
    yield running
    running.stop()


def local_urls_only(html: str) -> list[str]:
    urls = re.findall(r'(?:src|href)="([^"]*)"', html) + re.findall(r"url: *'([^']*)'", html)
    assert urls, "no URL found: the page format changed"
    assert "http://" not in html and "https://" not in html, "a page refers to another host"
    return urls


@pytest.mark.parametrize("path", ["/docs", "/redoc", "/viewer"])
def test_pages_refer_only_to_local_files_that_are_served(client, path):
    page = client.get(path)
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    for url in local_urls_only(page.text):
        if url.endswith("/") or url in ("docs", "/openapi.json"):
            continue
        asset = client.get(url if url.startswith("/") else f"/{url}")
        assert asset.status_code == 200, url
        assert asset.headers["content-type"].split(";")[0] in ("text/javascript", "text/css", "image/png"), url


def test_assets_are_the_bundled_files_and_nothing_else(client):
    served = client.get("/viewer/assets/viewer.js")
    assert served.content == (STATIC / "viewer.js").read_bytes()
    for name in ("../routes.py", "..%2F__init__.py", "missing.js", "docs/../../launch.py", "BUILD"):
        assert client.get(f"/viewer/assets/{name}").status_code == 404, name


def test_relative_urls_resolve_against_the_app_root(client):
    # the page's asset and API URLs are relative to <base>: the app's root_path (empty here), so a mount works
    page = client.get("/viewer").text
    assert '<base href="/">' in page and 'src="viewer/assets/viewer.js"' in page


def test_viewer_needs_the_key_when_keys_are_set(keyed):
    prompt = httpx.get(f"{keyed.url}/viewer")
    assert prompt.status_code == 401 and prompt.headers["www-authenticate"].startswith("Bearer")
    assert "This server needs an API key" in prompt.text and "viewer.js" not in prompt.text
    assert httpx.get(f"{keyed.url}/viewer/assets/viewer.js").status_code == 401
    wrong = httpx.get(f"{keyed.url}/viewer", cookies={"swivel_key": "guess"})
    assert wrong.status_code == 401 and "not valid" in wrong.text
    by_cookie = httpx.get(f"{keyed.url}/viewer", cookies={"swivel_key": quote(KEY)})
    by_header = httpx.get(f"{keyed.url}/viewer", headers={"authorization": f"Bearer {KEY}"})
    assert by_cookie.status_code == by_header.status_code == 200 and "viewer.js" in by_cookie.text
    assert httpx.get(f"{keyed.url}/viewer/assets/viewer.js", cookies={"swivel_key": KEY}).status_code == 200
    assert httpx.get(f"{keyed.url}/docs").status_code == 200  # the manual stays open
    frames = {"model": "kuka-iiwa14", "q": [[0.0] * 7]}
    assert httpx.post(f"{keyed.url}/v1/fk/frames", json=frames).status_code == 401  # the cookie is no API key
    assert httpx.post(f"{keyed.url}/v1/fk/frames", json=frames, cookies={"swivel_key": KEY}).status_code == 401


def test_the_key_prompt_opens_the_viewer_in_a_browser(keyed):
    with sync_api.sync_playwright() as playwright:
        browser = Browser(playwright, keyed.url)
        try:
            page = browser.page
            page.goto(f"{keyed.url}/viewer?model=kuka-iiwa14")
            page.locator("#key").fill("a wrong key")
            page.locator("#key-form button").click()
            page.wait_for_selector("text=That key is not valid.")
            page.locator("#key").fill(KEY)
            page.locator("#key-form button").click()
            idle(page)
            assert page.evaluate("window.swivelViewer.state.error") is None
            assert page.evaluate("window.swivelViewer.state.solves") >= 1  # its /v1 calls carried the key
            # the two prompts were 401 answers, which Chromium logs; nothing else may fail
            assert [e for e in browser.errors if "status of 401" not in e] == [] and not browser.foreign
        finally:
            browser.close()
