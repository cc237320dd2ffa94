#!/usr/bin/env python3
"""An OpenFace FeatureExtraction CSV to a FAP stream on the built-in face, with a plot.

    python3 examples/openface_to_fap.py TRACK.csv OUT.fap [PLOT.png]

Turns the track into a FAP stream as `fapkit track2fap --neutral-frame 0` does (rows where
tracking failed are skipped; the first usable frame is the neutral face; every frame becomes
the FDT of neutral -> frame and that FAP values on the default face, the paper's expression
transfer, with the head rotations), writes the stream and plots the lip-corner, jaw and brow
FAPs over time.
"""
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fapkit  # noqa: E402

PLOTTED = {3: "open_jaw", 12: "raise_l_cornerlip", 13: "raise_r_cornerlip", 31: "raise_l_i_eyebrow",
           32: "raise_r_i_eyebrow", 53: "stretch_l_cornerlip_o"}


def main(track_path, fap_path, plot_path=None):
    stream = fapkit.track_to_fap(track_path, neutral_index=0)
    values = stream.values
    fapkit.write_fap(fap_path, values, stream.mask, fps=stream.fps, name="openface")
    print(f"{track_path}: {len(values)} frames at {stream.fps:g} fps -> {fap_path}, "
          f"{int(stream.mask.any(axis=0).sum())} FAPs")
    if plot_path:
        seconds = np.arange(len(values)) / stream.fps
        figure, axes = plt.subplots(figsize=(8, 4), dpi=100)
        for fap, name in PLOTTED.items():
            axes.plot(seconds, values[:, fap - 1], label=f"{fap} {name}")
        axes.set_xlabel("time (s)")
        axes.set_ylabel("FAP value (FAPU)")
        axes.set_title("OpenFace track -> FAPs on the default face")
        axes.legend(fontsize=8, ncol=2)
        figure.tight_layout()
        figure.savefig(plot_path)
        print(f"plot: {plot_path}")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
