#!/usr/bin/env python3
"""Writes the mask scene of a spectrace scene: every dispersive dielectric becomes a white emitter,
everything else black, no lights. Rendered with whitted at one sample, its image is above zero
exactly where the camera sees a dispersive object first (spectrace compare --mask).

    bench/dispersive_mask.py SCENE.json MASK-SCENE.json
"""
import json
import sys


def constant_index(ior):
    return isinstance(ior, (int, float))


def main():
    source, target = sys.argv[1], sys.argv[2]
    scene = json.load(open(source))
    media = scene.get("media", {})

    def medium_disperses(name):
        return name in media and not constant_index(media[name].get("ior", 1.0))

    for name, m in scene["materials"].items():
        dispersive = m.get("type") == "dielectric" and (
            ("ior" in m and not constant_index(m["ior"]))
            or medium_disperses(m.get("inside", ""))
            or medium_disperses(m.get("outside", scene.get("medium", ""))))
        scene["materials"][name] = ({"type": "emissive", "radiance": 1} if dispersive
                                    else {"type": "lambert", "reflectance": 0})
    for key in ("lights", "background", "ambient"):
        scene.pop(key, None)
    scene["lights"] = []
    scene["render"] = {"integrator": "whitted", "spp": 1, "max_depth": 1}
    # Mesh files are named relative to the scene's folder: write the mask scene beside it if it has any.
    json.dump(scene, open(target, "w"), indent=1)


if __name__ == "__main__":
    main()
