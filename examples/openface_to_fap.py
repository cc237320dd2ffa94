#!/usr/bin/env python3
"""An OpenFace FeatureExtraction CSV to a FAP stream on the built-in face, with a plot.

    python3 examples/openface_to_fap.py TRACK.csv OUT.fap [PLOT.png]

Reads the tracked landmarks with fapkit (rows where tracking failed are skipped and counted),
takes the first frame as the neutral face, turns every frame into the FDT of neutral -> frame
and that into FAP values on the default face (the paper's expression transfer), writes the
stream and plots the lip-corner, jaw and brow FAPs over time.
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
    track = fapkit.read_landmark_track(track_path)
    values, mask = fapkit.track_to_fap(track, neutral_index=0)
    values = np.round(values)
    fapkit.write_fap(fap_path, values, np.tile(mask, (len(values), 1)), fps=track.fps, name="openface")
    print(f"{track_path}: {len(values)} frames ({track.skipped} rows skipped) at {track.fps:g} fps"
          f"{' (' + track.fps_note + ')' if track.fps_note else ''} -> {fap_path}, {int(mask.sum())} FAPs")
    if plot_path:
        seconds = np.arange(len(values)) / track.fps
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
