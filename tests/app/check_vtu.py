"""Reads a fragsph PVD series with meshio and checks fields, units and times."""
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np

d = sys.argv[1]
sets = list(ET.parse(f"{d}/particles.pvd").getroot().iter("DataSet"))
times = [float(s.get("timestep")) for s in sets]
assert len(sets) == 4, f"expected snapshots at 0, 0.2, 0.4 us and the end, got {times}"
assert times[0] == 0.0 and abs(times[1] - 0.2e-6) < 0.02e-6, times
fields = ["mass", "velocity", "density", "pressure", "stress", "von_mises", "plastic_strain", "temperature",
          "internal_energy", "failed", "fragment_id"]
for s in sets:
    m = meshio.read(f"{d}/{s.get('file')}")
    n = len(m.points)
    assert n == 1839, n
    for f in fields:
        assert f in m.point_data, f
        assert len(m.point_data[f]) == n
    assert m.point_data["stress"].shape == (n, 6)
    assert np.allclose(m.point_data["density"].mean(), 2710.0, rtol=0.05)
    assert np.all(m.point_data["temperature"] >= 290.0)
v0 = meshio.read(f"{d}/{sets[0].get('file')}").point_data["velocity"]
assert np.allclose(v0[:, 0], -600.0), "initial velocity -V along x"
print(f"ok: {len(sets)} snapshots, {len(fields)} fields, times {times}")
