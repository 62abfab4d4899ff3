#!/usr/bin/env python3
"""Writes a GEBCO-style bathymetry as CDL (ncgen -o OUT.nc OUT.cdl): int16 elevation(lat, lon),
metres, positive up, on a regular grid. For the README's real-file figures of --bathymetry.

  gebco_like.py from-roms FORECAST.nc OUT.cdl LON0 LON1 DLON LAT0 LAT1 DLAT
      each sample the h of the nearest rho point of a ROMS file (ncdump reads lon_rho, lat_rho,
      h, mask_rho); samples nearest a land point are 5 m up (land).
  gebco_like.py synthetic OUT.cdl LON0 LON1 DLON LAT0 LAT1 DLAT DEPTH [LONA,LATA,LONB,LATB,SHOAL]
      DEPTH metres everywhere, SHOAL metres in the box (a bank the forecast does not show).
"""

import math
import re
import subprocess
import sys


def ncdump_var(path, name):
    """A variable's values, unpacked (scale_factor, add_offset), as floats."""
    text = subprocess.run(["ncdump", "-v", name, path], check=True, capture_output=True,
                          text=True).stdout
    header, data = text.split("\ndata:\n", 1)
    scale = re.search(r"\b%s:scale_factor = ([-+0-9.eE]+)" % name, header)
    offset = re.search(r"\b%s:add_offset = ([-+0-9.eE]+)" % name, header)
    body = data.split(" %s =" % name, 1)[1].split(";", 1)[0]
    values = [float(v.rstrip("fFdDsSbBlL")) for v in body.replace("\n", " ").split(",")
              if v.strip() and v.strip() != "_"]
    s = float(scale.group(1).rstrip("fFdD")) if scale else 1.0
    o = float(offset.group(1).rstrip("fFdD")) if offset else 0.0
    return [v * s + o for v in values]


def axis(first, last, step):
    n = int(round((last - first) / step)) + 1
    return [first + step * k for k in range(n)]


def write_cdl(out, lats, lons, elevation, note):
    rows = []
    for j in range(len(lats)):
        rows.append("    " + ", ".join(str(int(v)) for v in elevation[j]))
    with open(out, "w") as f:
        f.write("// %s\nnetcdf gebco_like {\ndimensions:\n  lat = %d ;\n  lon = %d ;\n"
                % (note, len(lats), len(lons)))
        f.write("variables:\n  double lat(lat) ;\n    lat:standard_name = \"latitude\" ;\n"
                "    lat:units = \"degrees_north\" ;\n  double lon(lon) ;\n"
                "    lon:standard_name = \"longitude\" ;\n    lon:units = \"degrees_east\" ;\n"
                "  short elevation(lat, lon) ;\n    elevation:units = \"m\" ;\n"
                "    elevation:standard_name = \"height_above_mean_sea_level\" ;\n")
        f.write("data:\n  lat = %s ;\n  lon = %s ;\n  elevation =\n%s ;\n}\n"
                % (", ".join("%.6f" % v for v in lats), ", ".join("%.6f" % v for v in lons),
                   ",\n".join(rows)))


def from_roms(path, out, lon0, lon1, dlon, lat0, lat1, dlat):
    lon = ncdump_var(path, "lon_rho")
    lat = ncdump_var(path, "lat_rho")
    h = ncdump_var(path, "h")
    mask = ncdump_var(path, "mask_rho")
    lons, lats = axis(lon0, lon1, dlon), axis(lat0, lat1, dlat)
    near = [c for c in range(len(lon))
            if lon0 - 0.2 < lon[c] < lon1 + 0.2 and lat0 - 0.1 < lat[c] < lat1 + 0.1]
    kx = math.cos(math.radians(0.5 * (lat0 + lat1)))
    elevation = []
    for la in lats:
        row = []
        for lo in lons:
            best = min(near, key=lambda c: ((lon[c] - lo) * kx) ** 2 + (lat[c] - la) ** 2)
            row.append(5 if mask[best] == 0 else -round(h[best]))
        elevation.append(row)
    write_cdl(out, lats, lons, elevation,
              "GEBCO-style, from the h of %s (nearest rho point; land 5 m up)" % path)


def synthetic(out, lon0, lon1, dlon, lat0, lat1, dlat, depth, shoal=None):
    lons, lats = axis(lon0, lon1, dlon), axis(lat0, lat1, dlat)
    box = [float(v) for v in shoal.split(",")] if shoal else None
    elevation = []
    for la in lats:
        row = []
        for lo in lons:
            d = depth
            if box and box[0] <= lo <= box[2] and box[1] <= la <= box[3]:
                d = box[4]
            row.append(-round(d))
        elevation.append(row)
    write_cdl(out, lats, lons, elevation,
              "GEBCO-style, synthetic: %g m deep, shoal %s" % (depth, shoal))


def main(argv):
    if len(argv) >= 10 and argv[1] == "from-roms":
        from_roms(argv[2], argv[3], *map(float, argv[4:10]))
    elif len(argv) in (10, 11) and argv[1] == "synthetic":
        synthetic(argv[2], *map(float, argv[3:10]), *(argv[10:11]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
