"""The pictures users look at: a top-down map after the run and a Gantt chart of the task log."""
from __future__ import annotations

import matplotlib.image as mpimg

from app.projection.pictures import gantt_png, top_down_png


def test_top_down_and_gantt_pngs(howto_runs, tmp_path):
    run = howto_runs["kitchen"]
    top = top_down_png(run, tmp_path / "top.png")
    gantt = gantt_png(run, tmp_path / "gantt.png")
    for path, min_w in ((top, 1000), (gantt, 1000)):
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        img = mpimg.imread(path)
        assert img.shape[1] >= min_w
        assert img[..., :3].std() > 0.05                          # not a blank canvas
