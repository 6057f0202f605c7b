#!/usr/bin/env python3
"""The HTML report in a real browser (Debian's headless chromium, over the DevTools
protocol): what a person sees. Usage: html_report.py REPORT_DIR FAILING_CASE SIZE SHOT.png

Checks: every image on the page loads with its natural size (SIZE x SIZE for the case
images); the failing case is the first case listed; the reference swaps to the render
in place on hover and back when the mouse leaves, and a click pins it; the summary
shows the counts. Exit 77 (ctest SKIP) when chromium is not installed.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402


def main(report, failing, size, shot):
    exe = cdp.find_chromium()
    if not exe:
        print("SKIP: chromium is not installed (apt-get install chromium; it is in scripts/deps.txt)")
        return 77
    url = "file://" + os.path.abspath(os.path.join(report, "index.html"))
    b = cdp.Browser(exe)
    try:
        s = b.open(url)
        # Wait for every image (decoding is asynchronous after the load event).
        b.eval(s, "Promise.all([...document.images].map(i => i.decode().catch(() => null)))")
        imgs = b.eval(s, "[...document.images].map(i => ({src: i.getAttribute('src'), ok: i.complete,"
                         " w: i.naturalWidth, h: i.naturalHeight, thumb: i.classList.contains('thumb')}))")
        assert imgs, "no images on the page"
        broken = [i for i in imgs if not i.get("ok") or i["w"] == 0]
        assert not broken, "images that did not load: %s" % broken
        wrong = [i for i in imgs if (i["w"], i["h"]) != (size, size)]
        assert not wrong, "images not %dx%d: %s" % (size, size, wrong)
        print("ok: %d images loaded, each %dx%d" % (len(imgs), size, size))

        order = b.eval(s, "[...document.querySelectorAll('[data-verdict][data-name]')].map(e => [e.dataset.name, e.dataset.verdict])")
        assert order[0] == [failing, "fail"], "the first case listed is %s, not the failing %s" % (order[0], failing)
        assert all(v == "pass" for _, v in order[1:]), order
        print("ok: the failing case %s is listed first, then %d passing" % (failing, len(order) - 1))

        # Four figures for the failing case, visible side by side.
        figs = b.eval(s, "[...document.querySelectorAll('article.case figure')].map(f => {const r = f.getBoundingClientRect();"
                         " return [f.querySelector('figcaption').innerText, r.width > 0 && r.height > 0, Math.round(r.top)]})")
        captions = [c.split(" ")[0] for c, _, _ in figs]
        assert captions == ["reference", "render", "difference", "failing"], captions
        assert all(vis for _, vis, _ in figs), figs
        assert len({top for _, _, top in figs}) == 1, "the four images are not side by side: %s" % figs

        swap = "document.querySelector('figure.swap img')"
        state = "(() => { const i = %s; return [i.getAttribute('src'), document.querySelector('figure.swap .which').innerText," \
                " i.complete && i.naturalWidth]; })()" % swap
        ref, render = b.eval(s, "[%s.dataset.reference, %s.dataset.render]" % (swap, swap))
        assert b.eval(s, state)[0] == ref
        rect = b.eval(s, "(() => { const r = %s.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; })()" % swap)
        b.mouse(s, "mouseMoved", *rect)
        b.eval(s, "%s.decode().catch(() => null)" % swap)
        src, label, w = b.eval(s, state)
        assert (src, label) == (render, "render") and w == size, "hover did not show the render: %s" % [src, label, w]
        b.mouse(s, "mouseMoved", 5, 5)
        assert b.eval(s, state)[:2] == [ref, "reference"], "leaving did not bring the reference back"
        b.click(s, *rect)
        b.mouse(s, "mouseMoved", 5, 5)
        assert b.eval(s, state)[:2] == [render, "render"], "a click did not pin the render"
        b.click(s, *rect)
        b.mouse(s, "mouseMoved", 5, 5)
        assert b.eval(s, state)[:2] == [ref, "reference"], "a second click did not unpin"
        print("ok: hover and click swap the reference and the render in place")

        summary = b.eval(s, "document.getElementById('summary').innerText")
        assert summary.startswith("%d passed, 1 failed" % (len(order) - 1)), summary
        bless = b.eval(s, "document.querySelector('article.case code.bless').innerText")
        assert bless.startswith("shadercheck bless ") and bless.endswith(failing + ".yaml"), bless
        b.screenshot(s, shot)
        print("ok: summary %r, bless command %r; screenshot %s" % (summary, bless, shot))
    finally:
        b.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]))
