#!/usr/bin/env python3
"""Rebuilds every link's force-elongation curve of yade's wire-net record from its materials
and rest lengths alone, and compares it with the curve yade made.

usage: check_wire_curves.py DIR

DIR is what verification/yade/wire_net_tensile.py wrote (materials.json, links.csv, link_curves.csv).
The curve is the one materials.json's "law" states (yade's WirePM, type 0): what a talus link
must compute from the same inputs. Prints the largest relative difference over every point and
stiffness; exits 1 when it is over 1e-7 (the csv keeps 9 digits), 0 otherwise.
"""
import csv
import json
import math
import os
import sys


def wire_curve(rest_m, material, double_twist):
    """(elastic stiffness n/m, [(elongation m, force n)] from the origin) of one link."""
    d = material["diameter_m"]
    area = math.pi * d * d / 4.0
    points = [(eps * rest_m, sigma * area) for eps, sigma in material["strain_stress_pa"]]
    k = points[0][1] / points[0][0]
    if double_twist:
        alpha = math.atan(rest_m / (3.0 * math.pi * d))
        k_h = k * (rest_m * d / area) / (48.0 * math.cos(alpha) * (
            41.0 / 9.0 * (1.0 + material["poisson"]) + 17.0 / 4.0 * math.tan(alpha) ** 2))
        k = 2.0 * (material["lambda_k"] * k_h + (1.0 - material["lambda_k"]) * k)
        scale = k * points[0][0] / points[0][1]
        points = [(points[0][0], k * points[0][0])] + [
            (material["lambda_eps"] * u, scale * f) for u, f in points[1:]]
    return k, [(0.0, 0.0)] + points


def relative(a, b):
    return abs(a - b) / max(abs(b), 1e-12)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: check_wire_curves.py DIR")
    folder = sys.argv[1]
    with open(os.path.join(folder, "materials.json")) as f:
        materials = {m["name"]: m for m in json.load(f)["materials"]}
    with open(os.path.join(folder, "links.csv")) as f:
        links = list(csv.DictReader(f))
    made = {}
    with open(os.path.join(folder, "link_curves.csv")) as f:
        for r in csv.DictReader(f):
            made.setdefault(int(r["link"]), []).append(
                (float(r["elongation_m"]), float(r["force_n"])))
    worst, where = 0.0, None
    for link in links:
        k, points = wire_curve(float(link["rest_length_m"]), materials[link["material"]],
                               link["double_twist"] == "1")
        yade = made[int(link["link"])]
        if len(points) != len(yade):
            sys.exit("link %s: %d points, yade has %d" % (link["link"], len(points), len(yade)))
        diffs = [relative(k, float(link["kn_n_per_m"]))]
        diffs += [relative(u, uy) for (u, _), (uy, _) in zip(points[1:], yade[1:])]
        diffs += [relative(f, fy) for (_, f), (_, fy) in zip(points[1:], yade[1:])]
        if max(diffs) > worst:
            worst, where = max(diffs), link["link"]
    print("check_wire_curves: %d links, largest relative difference %.2e (link %s)"
          % (len(links), worst, where))
    return 1 if worst > 1e-7 else 0


if __name__ == "__main__":
    sys.exit(main())
