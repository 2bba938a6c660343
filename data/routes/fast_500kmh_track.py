#!/usr/bin/env python3
"""Writes fast_500kmh_track.csv: the fast route's trajectory, 500 km/h at 2000 m over the
Shenyang region with coordinated 30-degree-bank turns, one row every 0.5 s.

The Kitty Hawk 500 cannot fly 500 km/h level (its published maximum is 400 km/h), so this run is
a kinematic trajectory replayed by fvss-fly --headless (the route's "trajectory_csv"), in the
columns fvss-fly --csv writes. Deterministic: the same script writes the same bytes."""
import math

SPEED = 500 / 3.6            # m/s
ALTITUDE = 2000.0            # m MSL
BANK = math.radians(30)
ROLL_RATE = math.radians(15)  # rad/s rolling into and out of the turns
DT = 0.5
LAT0 = 41.8
M_PER_DEG_LAT = 111132.0
M_PER_DEG_LON = 111320.0 * math.cos(math.radians(LAT0))
WAYPOINTS = [(41.95, 123.55), (41.86, 123.90), (41.60, 123.76), (41.74, 123.30), (41.98, 123.25)]


def main():
    lat, lon, heading, roll, t = 41.62, 123.20, math.radians(40), 0.0, 0.0
    rows = []
    target = 0
    while target < len(WAYPOINTS):
        wlat, wlon = WAYPOINTS[target]
        dn = (wlat - lat) * M_PER_DEG_LAT
        de = (wlon - lon) * M_PER_DEG_LON
        if math.hypot(dn, de) < 1500:
            target += 1
            continue
        error = math.remainder(math.atan2(de, dn) - heading, 2 * math.pi)
        wanted_roll = math.copysign(BANK, error) if abs(error) > math.radians(2) else 0.0
        roll += max(-ROLL_RATE * DT, min(ROLL_RATE * DT, wanted_roll - roll))
        rows.append((t, lat, lon, ALTITUDE, math.degrees(heading) % 360, 0.0, math.degrees(roll)))
        heading += 9.80665 * math.tan(roll) / SPEED * DT
        lat += SPEED * math.cos(heading) * DT / M_PER_DEG_LAT
        lon += SPEED * math.sin(heading) * DT / M_PER_DEG_LON
        t += DT
    with open("fast_500kmh_track.csv", "w") as out:
        out.write("time_s,latitude_deg,longitude_deg,altitude_m,heading_true_deg,pitch_deg,roll_deg\n")
        for r in rows:
            out.write("%.1f,%.7f,%.7f,%.1f,%.4f,%.1f,%.4f\n" % r)


if __name__ == "__main__":
    main()
