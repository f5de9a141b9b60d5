#!/usr/bin/env python3
"""The colours of the catalogue's metals by colour-science, independently of spectrace's own CIE
code: the reference values of tests/unit/test_metals.cpp (MetalColours).

For each metal of host/spectral/metals.cpp (its rows read from that file), the reflectance at normal
incidence in vacuum, R = ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2), at every nm from 360 to 830 (air
wavelengths, as in every scene; the table is read at the vacuum wavelength l n_air(l), Ciddor 1996,
and linearly between rows, as spectrace reads it); its CIE 1931 2-degree XYZ under colour-science's
D65, white Y = 100 (ASTM E308 "Integration").

    python3 -m venv v && v/bin/pip install colour-science==0.4.4 && v/bin/python tools/metal_colours.py
"""
import pathlib
import re

import colour
import numpy as np

source = (pathlib.Path(__file__).parent.parent / "host/spectral/metals.cpp").read_text()


def air_index(nm):
    s2 = 1.0 / (nm * 1e-3) ** 2
    return 1.0 + 0.05792105 / (238.0185 - s2) + 0.00167917 / (57.362 - s2)


nm = np.arange(360, 831, 1.0)
cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
d65 = colour.SDS_ILLUMINANTS["D65"]
for name, body in re.findall(r"k([A-Z][a-z])Rows = \{(.*?)\};", source, re.S):
    rows = np.array([[float(x) for x in r.split(",")] for r in re.findall(r"\{([-+0-9.eE, ]+)\}", body)])
    um = nm * air_index(nm) * 1e-3
    n = np.interp(um, rows[:, 0], rows[:, 1])
    k = np.interp(um, rows[:, 0], rows[:, 2])
    r = ((n - 1) ** 2 + k**2) / ((n + 1) ** 2 + k**2)
    sd = colour.SpectralDistribution(dict(zip(nm, r)), name=name)
    xyz = colour.sd_to_XYZ(sd, cmfs, d65, method="Integration")
    print(f'{{"{name}", {{{xyz[0]:.5f}, {xyz[1]:.5f}, {xyz[2]:.5f}}}}},  // {len(rows)} rows')
