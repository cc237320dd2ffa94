#!/usr/bin/env python3
"""A face photograph warped by every expression of the library, side by side (the paper's Figure 8).

    python3 examples/expression_gallery.py IMAGE LANDMARKS OUT.png [--layout L]

LANDMARKS are the photograph's landmarks in its pixels (.pts, CK+ text, OpenFace CSV, MediaPipe;
68 points for the dlib/300-W layout). Each expression is applied at intensity 1 where its field
does not fold the photograph, else at 95% of the largest intensity that does not fold; the
intensities used are printed. The sheet shows the face (the landmarks' box and half as much again
on each side): neutral first, then the six expressions, in one row.
"""
import argparse

import numpy as np

import fapkit


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("image")
    parser.add_argument("landmarks")
    parser.add_argument("out")
    parser.add_argument("--layout", default=None)
    args = parser.parse_args()

    photo = fapkit.read_image(args.image)
    # The landmarks in pixels (fapkit reads them with y up), and the face's box around them.
    points = fapkit.read_landmarks(args.landmarks, layout=args.layout).points * np.array([1, -1])
    low, high = np.nanmin(points, axis=0), np.nanmax(points, axis=0)
    margin = 0.5 * (high - low)
    left, top = np.maximum(low - margin, 0).astype(int)
    right, bottom = np.minimum(high + margin, [photo.shape[1], photo.shape[0]]).astype(int)
    panels = [photo]
    for name, table in fapkit.expression_library().items():
        # The fold check of the whole table first, then the picture at the intensity it allows.
        _, check = fapkit.warp(photo, args.landmarks, table, layout=args.layout, allow_folds=True)
        intensity = 1.0 if not check["folds"] else 0.95 * check["fold_free_intensity"]
        picture, _ = fapkit.warp(photo, args.landmarks, table, layout=args.layout, intensity=intensity)
        print(f"{name}: intensity {intensity:.2f} (fold-free up to {check['fold_free_intensity']:.2f})")
        panels.append(picture)
    faces = [panel[top:bottom, left:right] for panel in panels]
    gap = np.full((bottom - top, 8) + photo.shape[2:], 255, dtype=np.uint8)
    sheet = np.concatenate([part for face in faces for part in (face, gap)][:-1], axis=1)
    fapkit.write_png(args.out, sheet)
    print(f"{args.out}: {sheet.shape[1]} x {sheet.shape[0]}, neutral then {', '.join(fapkit.expression_library())}")


if __name__ == "__main__":
    main()
