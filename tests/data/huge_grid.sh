#!/bin/sh
# Prints the CDL of a forecast whose header declares a large lon/lat grid (arguments: latitudes,
# longitudes) with valid axes but no velocity data. As netCDF-4 (ncgen -k nc4) the unwritten
# chunks take no space, so the file is small while the grid it declares is not.
n_lat=$1
n_lon=$2
cat <<CDL
netcdf huge_grid {
dimensions:
  time = 1 ;
  lat = $n_lat ;
  lon = $n_lon ;
variables:
  double time(time) ;
    time:units = "hours since 2024-01-01T00:00:00Z" ;
  double lat(lat) ;
    lat:units = "degrees_north" ;
  double lon(lon) ;
    lon:units = "degrees_east" ;
  float u(time, lat, lon) ;
    u:standard_name = "eastward_sea_water_velocity" ;
    u:_FillValue = -999.f ;
  float v(time, lat, lon) ;
    v:standard_name = "northward_sea_water_velocity" ;
    v:_FillValue = -999.f ;
data:
  time = 0 ;
CDL
awk -v n="$n_lat" 'BEGIN { printf "  lat = "; for (j = 0; j < n; ++j) printf "%s%.6f", (j ? ", " : ""), -80 + 160 * j / n; print " ;" }'
awk -v n="$n_lon" 'BEGIN { printf "  lon = "; for (i = 0; i < n; ++i) printf "%s%.6f", (i ? ", " : ""), -179 + 358 * i / n; print " ;" }'
echo "}"
