#!/usr/bin/env bash
# Converts an x-io Gait-Tracking CSV (Time (s), Gyroscope X/Y/Z (deg/s), Accelerometer X/Y/Z (g)) to a
# Passo recording CSV, keeping every value as it is: the units header says g and deg/s.
# Usage: convert_xio.sh short_walk.csv > xio_short_walk.csv
set -euo pipefail
in=$1
echo "# passo-recording: 1"
echo "# units: acc=g gyr=deg/s"
echo "# device: x-io NGIMU (foot-mounted, nominally 400 Hz)"
echo "# source: x-io Technologies Gait-Tracking, $(basename "$in") at ac0dbf6271d1ceb3d6ea90cec09976ec4bd9dc76 (MIT licence, see LICENSE-xio.md)"
echo "# reference: closed loop, the walk ends where it started"
echo "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z"
tail -n +2 "$in" | tr -d '\r' | awk -F, '{ print $1 "," $5 "," $6 "," $7 "," $2 "," $3 "," $4 }'
