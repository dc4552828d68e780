#!/usr/bin/env python3
"""How resolved acceleration control copes with model error: case 1 with the plant's added mass
(or drag coefficients) scaled, the controller keeping the nominal model.

For each scale factor the plant's model is edited (every body's added mass and added inertia, or
drag coefficients; --links-only leaves the vehicle's alone), assigned to the scenario
(scenario.model = model), and run with a controller built from the unedited scenario, so that
the controller's model is the nominal robot's. (A scenario builds its own controller from
scenario.model: uvms.run(scenario) alone would give the controller the edited model too, which
--matched shows.) Prints the band metrics of summary['checks'] per scale.

Run:  python3 examples/model_scales.py [--quantity added_mass|drag] [--scales 0.5 1 1.5]
                                       [--duration 40] [--links-only] [--matched]
"""

import argparse
import sys

import uvms


def scaled_model(model, quantity, scale, links_only):
    """A copy of `model` with `quantity` of its bodies multiplied by `scale`."""
    model = model.copy()
    for body in model.bodies[1:] if links_only else model.bodies:
        # each assignment is validated; assign whole new arrays (reading gives a copy)
        if quantity == "added_mass":
            body.added_mass = scale * body.added_mass
            body.added_inertia = scale * body.added_inertia
        else:
            body.drag_coefficients = scale * body.drag_coefficients
    return model


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quantity", choices=("added_mass", "drag"), default="added_mass")
    parser.add_argument("--scales", type=float, nargs="+", default=[0.5, 0.75, 1.0, 1.25, 1.5],
                        help="plant / nominal factors (default 0.5 0.75 1 1.25 1.5)")
    parser.add_argument("--duration", type=float, default=40.0, help="run length, s (default 40)")
    parser.add_argument("--links-only", action="store_true", help="leave the vehicle's alone")
    parser.add_argument("--matched", action="store_true",
                        help="give the controller the edited model too (no model error)")
    args = parser.parse_args()

    nominal = uvms.load_scenario("case1", {"duration": args.duration})
    rows = []
    for scale in args.scales:
        scenario = uvms.load_scenario("case1", {"duration": args.duration})
        scenario.model = scaled_model(nominal.model, args.quantity, scale, args.links_only)
        # a built-in controller keeps state: build a new one for every run
        controller = None if args.matched else nominal.make_controller()
        result = uvms.run(scenario, controller)
        rows.append((scale, result))

    bodies = "links" if args.links_only else "all bodies"
    model_of = "the plant's (edited)" if args.matched else "nominal"
    print(f"case 1, {args.duration:g} s: plant {args.quantity} of {bodies} x scale; "
          f"controller model {model_of}")
    checks = rows[0][1].summary["checks"]
    labels = [c["metric"].replace("_position", " pos").replace("_attitude", " att")
              + (" late" if c["window"] == "late" else "") for c in checks]
    print(f"{'scale':>6} " + " ".join(f"{label:>13}" for label in labels) + "  passed")
    print(f"{'band':>6} " + " ".join(
        f"{c['band']:>13.3g}" if c["band"] is not None else f"{'-':>13}" for c in checks))
    for scale, result in rows:
        cells = []
        for c in result.summary["checks"]:
            mark = "*" if c["status"] == "fail" else " "
            cells.append(f"{c['value']:>12.4g}{mark}" if c["value"] is not None else f"{'-':>13}")
        print(f"{scale:>6g} " + " ".join(cells) + f"  {'yes' if result.passed else 'no'}")
    print("max abs error per quantity, m or rad (worst axis); * beyond the band, - no data")
    return 0


if __name__ == "__main__":
    sys.exit(main())
