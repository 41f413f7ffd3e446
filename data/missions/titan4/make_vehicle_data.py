#!/usr/bin/env python3
"""Generate the representative Titan IV (IV-A class) mission data package: vehicle.json,
mission.json, mass_properties_<configuration>.csv and aero_<configuration>.csv.

Every input below is labelled in README.md (source / derivation / assumption / calibration
placeholder). srm_thrust.csv is NOT written here (make_srm_thrust.py owns it); this script reads
it only for the mean SRM thrust used to derive the SRM nozzle exit area.

Usage: python3 make_vehicle_data.py [output_dir]   (default: the directory of this file)
Python 3 standard library only; rerunning it reproduces the files byte for byte. Prints the
derived figures quoted in README.md.
"""
import json
import math
import os
import sys

G0 = 9.80665  # [m/s^2] standard gravity (exact)
P0 = 101325.0  # [Pa] sea-level standard pressure (US Standard Atmosphere 1976)
LB = 0.45359237  # [kg/lb] exact
NMI = 1852.0  # [m/nmi] exact
DEG = math.pi / 180.0

# ---- Public figures and paper values (README.md "source") -------------------------------------
# six-dof-top-paper.txt Table 4, six-DOF TOP column.
T_STAGE1_IGNITION = 116.975  # [s]
T_STAGE1_SHUTDOWN = 310.046  # [s]
T_STAGE2_SHUTDOWN = 531.005  # [s]
# Table 6: three-DOF optimal stage II propellant margin, no winds, 2119.0 lb.
EXPECTED_MARGIN_KG = round(2119.0 * LB, 1)

# ---- SRM (per motor; the vehicle flies two) ----------------------------------------------------
SRM_PROPELLANT = 265000.0  # [kg] srm_thrust.md (middle of the public 260-268 t)
SRM_ISP_VAC = 270.0  # [s] srm_thrust.md / titan4-public-data.md (C)
SRM_ISP_SL = 245.0  # [s] titan4-public-data.md (C); only used to derive the exit area
SRM_INERT = 53000.0  # [kg] derivation: liftoff-mass closure (public C figure 40.8 t)

# ---- Stage I: LR87-AJ-11, two chambers ----------------------------------------------------------
S1_USABLE = 158000.0  # [kg] assumption between the derived ~155 t and 2.44 MN x 193 s / Isp g0
S1_RESIDUAL = 1500.0  # [kg] trapped / unusable, assumption
S1_MIXTURE_RATIO = 1.91  # [-] oxidizer / fuel (B)
S1_ISP_VAC = 302.0  # [s] (B)
S1_ISP_SL = 250.0  # [s] (B), only to derive the exit area
S1_DRY = 7600.0  # [kg] assumption: Titan IIIE 15,000 lb stretched, incl. interstage
S1_BURN = T_STAGE1_SHUTDOWN - T_STAGE1_IGNITION  # [s] 193.071

# ---- Stage II: LR91-AJ-11 --------------------------------------------------------------------
S2_LOAD = 35000.0  # [kg] public derived ~35 t (C)
S2_RESIDUAL = 250.0  # [kg] assumption
S2_RESERVE = 300.0  # [kg] flight performance reserve, assumption
S2_MIXTURE_RATIO = 1.86  # [-] (B)
S2_ISP_VAC = 316.0  # [s] (B)
S2_ISP_SL = 160.0  # [s] (B), only to derive the exit area
S2_DRY = 2900.0  # [kg] assumption: Titan IIIE ~6,000 lb
S2_BURN = T_STAGE2_SHUTDOWN - T_STAGE1_SHUTDOWN  # [s] 220.959

FAIRING_MASS = 5000.0  # [kg] assumption (mass not public)
PAYLOAD_MASS = 13000.0  # [kg] payload the mass-property tables are built with (sizing_estimate.py)
# [kg] CALIBRATED payload flown (3-DOF flight, calm wind, 0.5 s): stage II margin about 2,100 lb
# (paper Table 6) with the cutoff true anomaly below; the difference from PAYLOAD_MASS is added
# at load as a rigid body (mass_properties_reference_mass).
PAYLOAD_FLOWN = 15700.0
# [deg] CALIBRATED true anomaly of the stage II cutoff on the park orbit: puts the argument of
# perigee at POI on the paper's 84.2 deg (Table 5).
CUTOFF_TRUE_ANOMALY = 16.2

# ---- Geometry (README.md "geometric model"); x from O_R (core centreline, stage I nozzle exit
# plane), positive forward along X_B; y right, z down. -----------------------------------------
R_CORE = 1.525  # [m] 3.05 m diameter (B)
R_TANK = 1.50  # [m] tank inner radius
RHO_OX = 1442.0  # [kg/m^3] N2O4 at 20 C
RHO_FUEL = 899.0  # [kg/m^3] Aerozine-50 at 20 C
RHO_PBAN = 1770.0  # [kg/m^3] PBAN propellant
SRM_Y = 3.35  # [m] SRM centreline offset (core radius + SRM radius + 0.30 m)
FAIRING_RADIUS = 2.54  # [m] 16.7 ft diameter fairing (A: "17 ft wide")

# Stage I tanks (fuel aft, oxidizer forward) and structure.
S1_FUEL_TANK = (4.0, 12.8)
S1_OX_TANK = (13.6, 23.9)
S2_FUEL_TANK = (27.4, 29.4)
S2_OX_TANK = (29.8, 32.1)
PAYLOAD_X = (34.4, 44.4)  # upper stage + spacecraft, a uniform cylinder of radius 1.5 m
PAYLOAD_RADIUS = 1.5
PAYLOAD_OFFSET_YZ = (0.025, -0.040)  # [m] lateral cg offset of the payload (assumption)
GRAIN = (1.0, 28.0, 1.45)  # SRM grain x range and outer radius [m]

# ---- Launch site and orbit ------------------------------------------------------------------
SITE_LAT = 28.562  # [deg] LC-40/41 (B)
SITE_LON = -80.577  # [deg]
SITE_HEIGHT = 3.0  # [m] above the ellipsoid, assumption
PAD_HEADING = 100.0  # [deg] azimuth of -Z_B on the pad, assumption
INSERTION_SPEED = 7830.0  # [m/s] inertial speed at POI (sizing_estimate.py), for the azimuth
TARGET_PERIGEE_NMI = 84.550  # Table 5, six-DOF POST
TARGET_APOGEE_NMI = 118.328
TARGET_INCLINATION = 28.62
TARGET_NODE = 30.29
TARGET_ARG_PERIGEE = 84.20
WGS84_A = 6378137.0
WGS84_E2 = 6.69437999014e-3
OMEGA_E = 7.292115e-5

# Stage 0 pitch schedule (start, end, pitch-over rate [deg/s], its rate of change [deg/s^2]):
# CALIBRATED (README.md): a 0.686 deg/s kick, then rates and angular accelerations fitted to keep
# alpha near zero over 25-131 s, scaled so that the stage I guidance's first command continues
# the attitude at 131 s (no jump at the hand-over).
PITCH_SEGMENTS = [(10.0, 25.0, 0.686, 0.0), (25.0, 55.0, 0.2572, 0.011123),
                  (55.0, 85.0, 0.4502, 0.001225), (85.0, 131.0, 0.2976, 0.000412)]
# Stage I burnout aim placeholders (sizing_estimate.py): radius, speed, radius rate.
S1_AIM = (6559.0e3, 4536.0, 167.0)

# SRM fit knots: the 44 knots titan::math::ChooseKnots picks for srm_thrust.csv (thrust_vac_N,
# not-a-knot ends); the unit test checks that ChooseKnots still returns exactly these.
SRM_KNOTS_TEXT = """
0.000 0.125 0.150 0.225 0.275 0.300 0.425 0.500 0.575 0.600 0.675 0.750 0.850 1.000 1.500 2.250
5.000 8.000 17.000 25.000 30.000 38.000 39.000 44.000 53.000 58.000 60.000 68.000 75.000 90.000
99.000 100.000 104.000 104.250 105.000 106.250 110.250 112.250 114.250 116.000 118.250 120.000
121.250 122.000"""
SRM_KNOTS = [float(k) for k in SRM_KNOTS_TEXT.split()]


def q(value, unit):
    """A quantity object of the mission files."""
    return {"value": value, "unit": unit}


def r6(x):
    return float(f"{x:.6g}")


# ---- Derived numbers (README.md "derivation") ------------------------------------------------
def read_srm_table(path):
    t, f = [], []
    with open(path, encoding="ascii") as fh:
        header = None
        for line in fh:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
                continue
            row = [float(c) for c in line.split(",")]
            t.append(row[0])
            f.append(row[1])
    return t, f


def derive(srm_t, srm_f):
    d = {}
    impulse = sum(0.5 * (srm_f[i] + srm_f[i + 1]) * (srm_t[i + 1] - srm_t[i])
                  for i in range(len(srm_t) - 1))
    d["srm_mean_thrust"] = impulse / (srm_t[-1] - srm_t[0])
    # F_sl = F_vac - p0 A_e and F_sl / F_vac = Isp_sl / Isp_vac (same flow): A_e from the mean.
    d["srm_exit_area"] = round(d["srm_mean_thrust"] * (1.0 - SRM_ISP_SL / SRM_ISP_VAC) / P0, 3)
    d["s1_flow"] = S1_USABLE / S1_BURN
    d["s1_chamber_thrust"] = round(0.5 * d["s1_flow"] * S1_ISP_VAC * G0, 1)
    d["s1_exit_area"] = round(d["s1_chamber_thrust"] * (1.0 - S1_ISP_SL / S1_ISP_VAC) / P0, 4)
    burnt2 = S2_LOAD - S2_RESIDUAL - S2_RESERVE - EXPECTED_MARGIN_KG
    d["s2_burnt"] = burnt2
    d["s2_flow"] = burnt2 / S2_BURN
    d["s2_thrust"] = round(d["s2_flow"] * S2_ISP_VAC * G0, 1)
    d["s2_exit_area"] = round(d["s2_thrust"] * (1.0 - S2_ISP_SL / S2_ISP_VAC) / P0, 4)
    d["liftoff"] = (2 * (SRM_PROPELLANT + SRM_INERT) + S1_USABLE + S1_RESIDUAL + S1_DRY + S2_LOAD +
                    S2_DRY + FAIRING_MASS + PAYLOAD_MASS)
    # Flight azimuth: inertial azimuth of the plane through the site (geocentric latitude) with
    # the target inclination, turned into the Earth-relative azimuth at the insertion speed.
    lat = SITE_LAT * DEG
    latc = math.atan((1.0 - WGS84_E2) * math.tan(lat))
    inc = TARGET_INCLINATION * DEG
    az_i = math.asin(math.cos(inc) / math.cos(latc))
    n = WGS84_A / math.sqrt(1.0 - WGS84_E2 * math.sin(lat) ** 2)
    rho = (n + SITE_HEIGHT) * math.cos(lat)  # distance from the spin axis
    v_rot = OMEGA_E * rho
    az_r = math.atan2(INSERTION_SPEED * math.sin(az_i) - v_rot, INSERTION_SPEED * math.cos(az_i))
    d["geocentric_latitude"] = latc / DEG
    d["inertial_azimuth"] = az_i / DEG
    d["site_rotation_speed"] = v_rot
    d["flight_azimuth"] = round(az_r / DEG, 2)
    # Epoch Earth rotation angle: the node lies Delta-lambda west of the site in inertial
    # longitude (ascending pass, argument of latitude u at the site).
    u = math.asin(math.sin(latc) / math.sin(inc))
    dlam = math.atan2(math.cos(inc) * math.sin(u), math.cos(u))
    theta0 = (TARGET_NODE * DEG + dlam - SITE_LON * DEG) % (2 * math.pi)
    d["site_argument_of_latitude"] = u / DEG
    d["node_to_site_longitude"] = dlam / DEG
    d["theta0"] = round(theta0 / DEG, 2)
    # Roll: a positive roll rate about X_B (up on the pad) turns -Z_B from north towards west,
    # so the heading of -Z_B changes by -(integral of the roll rate).
    d["roll_rate"] = round(-(d["flight_azimuth"] - PAD_HEADING) / 3.0, 4)
    return d


# ---- Geometric mass model ----------------------------------------------------------------------
def zero3():
    return [[0.0] * 3 for _ in range(3)]


def diag(a, b, c):
    m = zero3()
    m[0][0], m[1][1], m[2][2] = a, b, c
    return m


def shell(m, x0, x1, r, y=0.0, z=0.0):
    """Thin cylindrical shell along x."""
    length = x1 - x0
    return (m, (0.5 * (x0 + x1), y, z), diag(m * r * r, m * (r * r / 2 + length ** 2 / 12),
                                            m * (r * r / 2 + length ** 2 / 12)))


def solid(m, x0, x1, r, y=0.0, z=0.0):
    """Solid cylinder along x (liquid columns, engines, the payload)."""
    length = x1 - x0
    return (m, (0.5 * (x0 + x1), y, z), diag(m * r * r / 2, m * (r * r / 4 + length ** 2 / 12),
                                            m * (r * r / 4 + length ** 2 / 12)))


def annulus(m, x0, x1, r_out, r_in, y=0.0, z=0.0):
    """Thick-walled cylinder (SRM grain with its central port)."""
    length = x1 - x0
    s = r_out * r_out + r_in * r_in
    return (m, (0.5 * (x0 + x1), y, z), diag(m * s / 2, m * (s / 4 + length ** 2 / 12),
                                            m * (s / 4 + length ** 2 / 12)))


def cone_shell(m, x_base, height, r, y=0.0, z=0.0):
    """Thin conical shell, base at x_base, apex forward; cg a third of the height up."""
    j = m * (r * r / 4 + height ** 2 / 18)
    return (m, (x_base + height / 3.0, y, z), diag(m * r * r / 2, j, j))


def liquid(m, tank, rho):
    """Liquid settled at the aft end of the tank (draining from the top)."""
    h = m / (rho * math.pi * R_TANK ** 2)
    if h > tank[1] - tank[0] + 1e-9:
        raise ValueError(f"liquid {m} kg does not fit in tank {tank}")
    return solid(m, tank[0], tank[0] + max(h, 1e-9), R_TANK)


def srm_parts(propellant, side):
    y = side * SRM_Y
    x0, x1, r_out = GRAIN
    length = x1 - x0
    r_in = math.sqrt(max(r_out ** 2 - propellant / (RHO_PBAN * math.pi * length), 0.0))
    return [
        shell(40000.0, 0.5, 28.5, R_CORE, y),  # case, 7 segments
        solid(5000.0, -1.5, 0.5, 1.0, y),  # nozzle
        cone_shell(4000.0, 28.5, 4.0, R_CORE, y),  # nose cone, TVC injectant system
        shell(4000.0, 0.5, 2.5, R_CORE, y),  # aft skirt, attach structure
        annulus(propellant, x0, x1, r_out, r_in, y),
    ]


def stage1_parts(propellant):
    ox = propellant * S1_MIXTURE_RATIO / (1.0 + S1_MIXTURE_RATIO)
    fuel = propellant - ox
    return [
        solid(900.0, 0.0, 3.8, 0.6, 0.0, 0.80),  # LR87 chamber 1 (the pair lies along Z_B)
        solid(900.0, 0.0, 3.8, 0.6, 0.0, -0.80),  # LR87 chamber 2
        shell(400.0, 2.5, 4.0, R_CORE),  # aft skirt, thrust structure
        shell(1050.0, S1_FUEL_TANK[0], S1_FUEL_TANK[1], R_CORE),
        solid(350.0, S1_FUEL_TANK[0], S1_OX_TANK[0], 0.15, 0.30, 1.70),  # external ox feed line
        shell(500.0, S1_FUEL_TANK[1], S1_OX_TANK[0], R_CORE),  # intertank
        shell(1700.0, S1_OX_TANK[0], S1_OX_TANK[1], R_CORE),
        shell(1800.0, S1_OX_TANK[1], 26.4, R_CORE),  # forward skirt + interstage
        liquid(fuel, S1_FUEL_TANK, RHO_FUEL),
        liquid(ox, S1_OX_TANK, RHO_OX),
    ]


def stage2_parts(propellant):
    ox = propellant * S2_MIXTURE_RATIO / (1.0 + S2_MIXTURE_RATIO)
    fuel = propellant - ox
    return [
        solid(590.0, 24.8, 27.6, 0.8),  # LR91
        shell(310.0, 26.4, S2_FUEL_TANK[0], R_CORE),  # aft skirt
        shell(460.0, S2_FUEL_TANK[0], S2_FUEL_TANK[1], R_CORE),
        shell(540.0, S2_OX_TANK[0], S2_OX_TANK[1], R_CORE),
        shell(800.0, S2_OX_TANK[1], PAYLOAD_X[0], R_CORE),  # forward skirt, guidance
        solid(200.0, 32.8, 33.6, 0.3, -1.20, 0.60),  # equipment pod off the axis
        liquid(fuel, S2_FUEL_TANK, RHO_FUEL),
        liquid(ox, S2_OX_TANK, RHO_OX),
    ]


def fairing_parts():
    return [shell(3000.0, PAYLOAD_X[0], 45.5, FAIRING_RADIUS),
            cone_shell(2000.0, 45.5, 6.0, FAIRING_RADIUS)]


def payload_radii_of_gyration():
    """Principal radii of gyration of the payload cylinder about its own cg [m]."""
    length = PAYLOAD_X[1] - PAYLOAD_X[0]
    kx = math.sqrt(PAYLOAD_RADIUS ** 2 / 2)
    ky = math.sqrt(PAYLOAD_RADIUS ** 2 / 4 + length ** 2 / 12)
    return [r6(kx), r6(ky), r6(ky)]


def payload_parts(mass):
    y, z = PAYLOAD_OFFSET_YZ
    return [solid(mass, PAYLOAD_X[0], PAYLOAD_X[1], PAYLOAD_RADIUS, y, z)]


def combine(parts):
    m = sum(p[0] for p in parts)
    c = [sum(p[0] * p[1][k] for p in parts) / m for k in range(3)]
    inertia = zero3()
    for pm, pc, pj in parts:
        d = [pc[k] - c[k] for k in range(3)]
        dd = sum(v * v for v in d)
        for i in range(3):
            for j in range(3):
                inertia[i][j] += pj[i][j] + pm * ((dd if i == j else 0.0) - d[i] * d[j])
    return m, c, inertia


def configuration_parts(name, srm_prop, s1_prop, s2_prop):
    parts = []
    if name == "stage0":
        parts += srm_parts(srm_prop, 1.0) + srm_parts(srm_prop, -1.0)
    if name in ("stage0", "stage1_fairing", "stage1"):
        parts += stage1_parts(s1_prop)
    parts += stage2_parts(s2_prop)
    if name in ("stage0", "stage1_fairing"):
        parts += fairing_parts()
    parts += payload_parts(PAYLOAD_MASS)
    return parts


def mass_property_rows(name):
    """Rows along the nominal propellant path of each configuration (mass increasing)."""
    s1_load = S1_USABLE + S1_RESIDUAL
    rows = []
    if name == "stage0":
        # SRM propellant first (full to empty), then the stage I propellant burnt between stage I
        # ignition and SRM separation (allowance 10 t, nominal ~6.6 t).
        for k in range(53):
            rows.append((SRM_PROPELLANT * (1.0 - k / 52.0), s1_load, S2_LOAD))
        for k in range(1, 6):
            rows.append((0.0, s1_load - 10000.0 * k / 5.0, S2_LOAD))
    elif name in ("stage1_fairing", "stage1"):
        for k in range(41):
            rows.append((0.0, s1_load - S1_USABLE * k / 40.0, S2_LOAD))
    else:
        usable2 = S2_LOAD - S2_RESIDUAL
        for k in range(41):
            rows.append((0.0, 0.0, S2_LOAD - usable2 * k / 40.0))
    out = []
    for srm_prop, s1_prop, s2_prop in rows:
        out.append(combine(configuration_parts(name, srm_prop, s1_prop, s2_prop)))
    out.sort(key=lambda r: r[0])
    return out


def write_mass_properties(path, name, rows):
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write(f"# Representative Titan IV mass properties, configuration {name}, against gross\n")
        f.write(f"# mass (payload {PAYLOAD_MASS:.0f} kg). cg from O_R (core centreline at the\n")
        f.write("# stage I nozzle exit plane) in body axes X_B forward, Y_B right, Z_B down;\n")
        f.write("# inertia tensor elements about the cg in B (ixy = -integral of x y dm, etc.).\n")
        f.write("# Generated by make_vehicle_data.py from the geometric model of README.md.\n")
        f.write("mass_kg,x_cg_m,y_cg_m,z_cg_m,ixx_kg_m2,iyy_kg_m2,izz_kg_m2,ixy_kg_m2,ixz_kg_m2,"
                "iyz_kg_m2\n")
        for m, c, j in rows:
            vals = [m, c[0], c[1], c[2], j[0][0], j[1][1], j[2][2], j[0][1], j[0][2], j[1][2]]
            f.write(f"{vals[0]:.3f},{vals[1]:.7f},{vals[2]:.9f},{vals[3]:.9f}," +
                    ",".join(f"{v:.2f}" for v in vals[4:7]) + "," +
                    ",".join(f"{v:.4f}" for v in vals[7:]) + "\n")


# ---- Aerodynamics --------------------------------------------------------------------------------
ATLAS_CA = [(0.0, .373), (0.5, .345), (0.9, .481), (1.0, .725), (1.1, .773), (1.4, .665),
            (2.0, .459), (2.5, .374), (3.5, .303), (6.0, .259)]
ATLAS_CNA = [(0.5, 0.056), (1.0, 0.074), (1.5, 0.069), (2.0, 0.073), (5.0, 0.080)]
MACH_GRID = [0.0, 0.5, 0.7, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.5, 2.0, 2.5, 3.0, 3.5, 5.0,
             6.0, 8.0, 10.0]
ANGLE_GRID = [-10.0, -6.0, -3.0, -1.0, 0.0, 1.0, 3.0, 6.0, 10.0]


def lin(points, x):
    if x <= points[0][0]:
        return points[0][1]
    if x >= points[-1][0]:
        return points[-1][1]
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x0 <= x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    raise AssertionError


# Per configuration: reference area and length, axial-force factor on the Atlas C_A, side/normal
# slope ratio, crossflow coefficient eta*Cdc*A_plan/S_ref, cp of the linear part against Mach
# (x_B station, m) and of the crossflow part (planform centroid), roll coupling.
AERO = {
    "stage0": dict(area=36.0, length=3.05, ca_factor=1.0, side_ratio=0.85, cross=7.0,
                   x_lin=[(0.0, 31.0), (0.9, 31.5), (1.0, 32.0), (1.5, 30.5), (2.0, 29.5),
                          (5.0, 28.5)], x_cross=19.7, roll=0.02),
    "stage1_fairing": dict(area=7.306, length=3.05, ca_factor=1.6, side_ratio=1.0, cross=16.0,
                           x_lin=[(0.0, 44.0), (1.0, 45.0), (2.0, 42.0), (5.0, 40.0)],
                           x_cross=27.0, roll=0.0),
    "stage1": dict(area=7.306, length=3.05, ca_factor=1.2, side_ratio=1.0, cross=14.0,
                   x_lin=[(0.0, 40.0), (1.0, 41.0), (2.0, 39.0), (5.0, 38.0)], x_cross=22.0,
                   roll=0.0),
    "stage2": dict(area=7.306, length=3.05, ca_factor=1.2, side_ratio=1.0, cross=6.0,
                   x_lin=[(0.0, 41.0), (1.0, 42.0), (2.0, 40.5), (5.0, 40.0)], x_cross=34.6,
                   roll=0.0),
}


def aero_row(cfg, mach, alpha_deg, beta_deg):
    a = AERO[cfg]
    al, be = alpha_deg * DEG, beta_deg * DEG
    nz = math.sin(al) * math.cos(be)  # crossflow components of the unit air velocity
    ny = math.sin(be)
    s = math.hypot(ny, nz)  # sin of the total angle of attack
    ca = a["ca_factor"] * lin(ATLAS_CA, mach)  # Mach only (the source is C_A(M))
    cna = lin(ATLAS_CNA, mach) / DEG  # [1/rad]
    cya = a["side_ratio"] * cna
    x_lin = lin(a["x_lin"], mach)
    x_cross = a["x_cross"]
    cross = a["cross"]
    cn_lin, cn_x = cna * nz, cross * nz * s
    cy_lin, cy_x = -cya * ny, -cross * ny * s
    cn = cn_lin + cn_x
    cy = cy_lin + cy_x
    cm = (cn_lin * x_lin + cn_x * x_cross) / a["length"]  # about O_R (x = 0)
    cyaw = (cy_lin * x_lin + cy_x * x_cross) / a["length"]
    # cp stations: the ratio of the parts (its limit where the force is zero)
    xcp_n = (cna * x_lin + cross * s * x_cross) / (cna + cross * s)
    xcp_s = (cya * x_lin + cross * s * x_cross) / (cya + cross * s)
    croll = a["roll"] * ny * nz  # antisymmetric in alpha and in beta; alpha, beta only
    return [ca, cy, cn, croll, cm, cyaw, xcp_n, xcp_s]


def write_aero(path, cfg):
    a = AERO[cfg]
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write(f"# Representative Titan IV aerodynamics, configuration {cfg}: force\n")
        f.write(f"# coefficients on S_ref = {a['area']} m^2, moment coefficients about O_R on\n")
        f.write(f"# S_ref and L_ref = {a['length']} m, cp stations x from O_R. Body axes X_B\n")
        f.write("# forward, Y_B right, Z_B down; alpha = atan2(w, u), beta = asin(v / |V|).\n")
        f.write("# Force q S (-c_axial, c_side, -c_normal); moment q S L (c_roll, c_pitch,\n")
        f.write("# c_yaw).\n")
        f.write("# Long format, mach slowest, beta fastest. Generated by make_vehicle_data.py\n")
        f.write("# from the Atlas SLV-3D data (README.md).\n")
        f.write("mach,alpha_deg,beta_deg,c_axial,c_side,c_normal,c_roll,c_pitch,c_yaw,"
                "x_cp_normal_m,x_cp_side_m\n")
        for mach in MACH_GRID:
            for al in ANGLE_GRID:
                for be in ANGLE_GRID:
                    vals = aero_row(cfg, mach, al, be)
                    cells = [f"{mach:g}", f"{al:g}", f"{be:g}"]
                    cells += [f"{v:.6g}" if abs(v) > 1e-15 else "0" for v in vals[:6]]
                    cells += [f"{v:.5f}" for v in vals[6:]]
                    f.write(",".join(cells) + "\n")


# ---- The JSON files ---------------------------------------------------------------------------
CONFIG_MASS_DEGREE = {"stage0": 10, "stage1_fairing": 8, "stage1": 8, "stage2": 8}


def vehicle_json(d):
    cfgs = []
    for name in ("stage0", "stage1_fairing", "stage1", "stage2"):
        a = AERO[name]
        cfgs.append({
            "name": name,
            "mass_properties": {"table": f"mass_properties_{name}.csv",
                                "polynomial_degree": CONFIG_MASS_DEGREE[name]},
            "aerodynamics": {
                "table": f"aero_{name}.csv",
                "reference_area": q(a["area"], "m^2"),
                "reference_length": q(a["length"], "m"),
                "moment_reference_point_m": [0.0, 0.0, 0.0],
                "depends_on": {
                    "c_axial": ["mach"],
                    "c_side": ["mach", "alpha", "beta"],
                    "c_normal": ["mach", "alpha", "beta"],
                    "c_roll": ["alpha", "beta"] if a["roll"] != 0.0 else [],
                    "c_pitch": ["mach", "alpha", "beta"],
                    "c_yaw": ["mach", "alpha", "beta"],
                    "x_cp_normal": ["mach", "alpha", "beta"],
                    "x_cp_side": ["mach", "alpha", "beta"],
                },
            },
        })
    return {
        "name": "Titan IV-A class, representative",
        "reference_point": "O_R, core centreline at the stage I nozzle exit plane",
        "srm": {
            "count": 2,
            "thrust_table": "srm_thrust.csv",
            "thrust_fit": {"knots": 44, "knot_times_s": SRM_KNOTS},
            "propellant_mass": q(SRM_PROPELLANT, "kg"),
            "inert_mass": q(SRM_INERT, "kg"),
            "isp_vac": q(SRM_ISP_VAC, "s"),
            "nozzle_exit_area": q(d["srm_exit_area"], "m^2"),
            "tail_off_imbalance": {"fraction": 0.05, "start": q(104.0, "s"),
                                   "ramp": q(2.0, "s")},
            "tvc": {"type": "liquid_injection", "max_deflection": q(5.0, "deg"),
                    "max_rate": q(20.0, "deg/s")},
            "motors": [
                {"name": "srm_right", "thrust_point_m": [-0.5, SRM_Y, 0.0]},
                {"name": "srm_left", "thrust_point_m": [-0.5, -SRM_Y, 0.0]},
            ],
        },
        "stages": [
            {
                "name": "stage1",
                "propellant_load": q(S1_USABLE + S1_RESIDUAL, "kg"),
                "residual": q(S1_RESIDUAL, "kg"),
                "reserve": q(0.0, "kg"),
                "dry_mass": q(S1_DRY, "kg"),
                "mixture_ratio": S1_MIXTURE_RATIO,
                "shutdown": "depletion",
                "engines": [
                    {"name": f"lr87_chamber_{k + 1}",
                     "thrust_vac": q(d["s1_chamber_thrust"], "N"),
                     "isp_vac": q(S1_ISP_VAC, "s"),
                     "nozzle_exit_area": q(d["s1_exit_area"], "m^2"),
                     "gimbal_point_m": [3.2, 0.0, z],
                     "tvc": {"type": "gimbal", "max_deflection": q(6.0, "deg"),
                             "max_rate": q(15.0, "deg/s")}}
                    for k, z in enumerate((0.80, -0.80))
                ],
            },
            {
                "name": "stage2",
                "propellant_load": q(S2_LOAD, "kg"),
                "residual": q(S2_RESIDUAL, "kg"),
                "reserve": q(S2_RESERVE, "kg"),
                "dry_mass": q(S2_DRY, "kg"),
                "mixture_ratio": S2_MIXTURE_RATIO,
                "shutdown": "guidance_cutoff",
                "roll_control_max_torque_N_m": 1500.0,
                "engines": [
                    {"name": "lr91",
                     "thrust_vac": q(d["s2_thrust"], "N"),
                     "isp_vac": q(S2_ISP_VAC, "s"),
                     "nozzle_exit_area": q(d["s2_exit_area"], "m^2"),
                     "gimbal_point_m": [27.4, 0.0, 0.0],
                     "tvc": {"type": "gimbal", "max_deflection": q(4.0, "deg"),
                             "max_rate": q(15.0, "deg/s")}}
                ],
            },
        ],
        "fairing": {"mass": q(FAIRING_MASS, "kg")},
        "payload": {
            "mass": q(PAYLOAD_FLOWN, "kg"),
            "mass_properties_reference_mass": q(PAYLOAD_MASS, "kg"),
            "cg_m": [0.5 * (PAYLOAD_X[0] + PAYLOAD_X[1]), PAYLOAD_OFFSET_YZ[0],
                     PAYLOAD_OFFSET_YZ[1]],
            "radii_of_gyration_m": payload_radii_of_gyration(),
        },
        "configurations": cfgs,
    }


def mission_json(d):
    def ev(name, trigger, **kw):
        e = {"name": name, "trigger": trigger}
        e.update(kw)
        return e

    events = [
        ev("go_inertial", "time", time=q(-4.0, "s")),
        ev("srm_ignition", "time", time=q(0.0, "s")),
        ev("roll_start", "time", time=q(6.0, "s")),
        ev("roll_end", "time", time=q(9.0, "s")),
        ev("pitch_yaw_start", "time", time=q(10.0, "s")),
        ev("load_relief_start", "time", time=q(25.0, "s")),
        ev("max_q", "max_dynamic_pressure"),
        ev("load_relief_end", "time", time=q(85.0, "s")),
        ev("stage0_staging", "axial_acceleration_below", threshold_g=1.3,
           armed_after=q(100.0, "s")),
        ev("stage1_ignition", "after", event="stage0_staging", delay=q(0.08, "s")),
        ev("srm_separation", "after", event="stage0_staging", delay=q(8.19, "s")),
        ev("stage1_guidance_start", "time", time=q(131.0, "s")),
        ev("fairing_separation", "heating_rate_below", threshold_W_m2=1135.0,
           armed_after_event="stage1_ignition"),
        ev("stage1_shutdown", "propellant_depletion", stage="stage1"),
        ev("stage12_separation", "after", event="stage1_shutdown", delay=q(0.69, "s")),
        ev("stage2_guidance_start", "time", time=q(315.0, "s")),
        ev("stage2_shutdown", "guidance_cutoff", stage="stage2"),
        ev("upper_stage_separation", "after", event="stage2_shutdown", delay=q(9.09, "s")),
    ]
    # On the pad +Z_B points along the pad heading (docs/models.md, conventions): the
    # pitch-over towards downrange is a NEGATIVE body pitch rate.
    segments = [{"start": q(a, "s"), "end": q(b, "s"), "pitch_rate": q(-w, "deg/s"),
                 "pitch_acceleration_deg_s2": -wdot if wdot else 0.0, "yaw_rate": q(0.0, "deg/s"),
                 "yaw_acceleration_deg_s2": 0.0} for a, b, w, wdot in PITCH_SEGMENTS]
    return {
        "name": "Titan IV-A class to park orbit (six-DOF TOP paper, Tables 4 and 5)",
        "vehicle": "vehicle.json",
        "launch_site": {
            "name": "Cape Canaveral LC-40/41",
            "latitude": q(SITE_LAT, "deg"),
            "longitude": q(SITE_LON, "deg"),
            "height": q(SITE_HEIGHT, "m"),
            "pad_heading": q(PAD_HEADING, "deg"),
        },
        "flight_azimuth": q(d["flight_azimuth"], "deg"),
        "epoch_earth_rotation_angle": q(d["theta0"], "deg"),
        "events": events,
        "stage0_steering": {
            "roll": {"start_event": "roll_start", "end_event": "roll_end",
                     "rate": q(d["roll_rate"], "deg/s")},
            "pitch_yaw_segments": segments,
        },
        "targets": {
            "park_orbit": {
                "perigee_altitude": q(TARGET_PERIGEE_NMI, "nmi"),
                "apogee_altitude": q(TARGET_APOGEE_NMI, "nmi"),
                "inclination": q(TARGET_INCLINATION, "deg"),
                "longitude_of_ascending_node": q(TARGET_NODE, "deg"),
                "argument_of_perigee": q(TARGET_ARG_PERIGEE, "deg"),
                "cutoff_true_anomaly": q(CUTOFF_TRUE_ANOMALY, "deg"),
            },
            "stage1_burnout_aim": {
                "radius": q(S1_AIM[0], "m"),
                "speed": q(S1_AIM[1], "m/s"),
                "radius_rate": q(S1_AIM[2], "m/s"),
            },
        },
        "propellant_margin": {
            "stage": "stage2",
            "definition": "stage II gross mass at cutoff minus its burnout mass",
            "burnout_mass_items": ["stage2_dry_mass", "payload_mass", "stage2_residual",
                                   "stage2_reserve"],
            "expected": q(EXPECTED_MARGIN_KG, "kg"),
        },
        "targeting": targeting(),
    }


# The targeting problem (the paper's Table 1): controls with their unit, scale and bounds;
# constraints with bounds and tolerances. Load limits: ASSUMPTIONS set so that they are active
# in the severe wind (bundled controls, 6-DOF: max q 704 psf calm 739, q-alpha 3349 psf deg,
# q-beta 1514 psf deg), as the optimiser must show it meets them. Park-orbit windows:
# ASSUMPTIONS, the insertion accuracy accepted, each at least three times the largest cutoff
# residual of the guidance measured on the bundled mission (6-DOF and 3-DOF, calm and severe,
# mission controls and optima: semi-major axis 22 m, e cos/sin omega 2.8e-5, inclination
# 6e-4 deg, node 3.8e-3 deg), so that they hold while the guidance reaches the orbit
# (common/targeting/targeting_spec.h says why they are windows).
MAX_Q_PSF = 730.0
MAX_Q_ALPHA_PSF_DEG = 3300.0
MAX_Q_BETA_PSF_DEG = 1450.0
MAX_ALPHA_AT_SRM_SEPARATION_DEG = 2.0


def targeting():
    controls = [{"name": "roll_rate", "quantity": "roll_rate", "unit": "deg/s", "scale": 0.1,
                 "lower": 3.0, "upper": 6.0}]
    for k, (a, b, w, wdot) in enumerate(PITCH_SEGMENTS, start=1):
        controls.append({"name": "pitch_rate_%d" % k, "quantity": "pitch_rate", "segment": k,
                         "unit": "deg/s", "scale": 0.05, "lower": -1.5, "upper": 0.0})
    for k in range(2, len(PITCH_SEGMENTS) + 1):
        controls.append({"name": "pitch_acceleration_%d" % k, "quantity": "pitch_acceleration",
                         "segment": k, "unit": "deg/s^2", "scale": 0.002, "lower": -0.05,
                         "upper": 0.05})
    for k in range(1, len(PITCH_SEGMENTS) + 1):
        controls.append({"name": "yaw_rate_%d" % k, "quantity": "yaw_rate", "segment": k,
                         "unit": "deg/s", "scale": 0.02, "lower": -0.5, "upper": 0.5})
    controls.append({"name": "stage1_aim_radius", "quantity": "stage1_aim_radius", "unit": "km",
                     "scale": 5.0, "lower": 6500.0, "upper": 6620.0})
    controls.append({"name": "stage1_aim_radius_rate", "quantity": "stage1_aim_radius_rate",
                     "unit": "m/s", "scale": 20.0, "lower": -100.0, "upper": 400.0})
    controls.append({"name": "stage2_cutoff_true_anomaly", "quantity": "stage2_cutoff_true_anomaly",
                     "unit": "deg", "scale": 0.5, "lower": 0.0, "upper": 40.0})
    constraints = [
        {"name": "max_q", "quantity": "max_dynamic_pressure", "unit": "psf", "upper": MAX_Q_PSF,
         "tolerance": 0.5},
        {"name": "q_alpha", "quantity": "q_alpha", "unit": "psf deg", "upper": MAX_Q_ALPHA_PSF_DEG,
         "tolerance": 5.0},
        {"name": "q_beta", "quantity": "q_beta", "unit": "psf deg", "upper": MAX_Q_BETA_PSF_DEG,
         "tolerance": 5.0},
        {"name": "alpha_at_srm_separation", "quantity": "alpha_at_srm_separation", "unit": "deg",
         "lower": -MAX_ALPHA_AT_SRM_SEPARATION_DEG, "upper": MAX_ALPHA_AT_SRM_SEPARATION_DEG,
         "tolerance": 0.01},
        {"name": "poi_semi_major_axis", "quantity": "semi_major_axis", "unit": "km",
         "equals": "park_orbit", "window": 0.1, "tolerance": 0.01},
        {"name": "poi_e_cos_arg_perigee", "quantity": "e_cos_arg_perigee", "equals": "park_orbit",
         "window": 1e-4, "tolerance": 1e-5},
        {"name": "poi_e_sin_arg_perigee", "quantity": "e_sin_arg_perigee", "equals": "park_orbit",
         "window": 1e-4, "tolerance": 1e-5},
        {"name": "poi_inclination", "quantity": "inclination", "unit": "deg",
         "equals": "park_orbit", "window": 0.01, "tolerance": 0.001},
        {"name": "poi_node", "quantity": "node", "unit": "deg", "equals": "park_orbit",
         "window": 0.02, "tolerance": 0.002},
    ]
    return {"ks_rho": 100.0, "controls": controls, "constraints": constraints}


def dump_json(value, indent=0, width=100, prefix=0):
    """JSON text: a value that fits on its line (after `prefix` characters of key) stays inline;
    otherwise objects and arrays are expanded one member per line, and arrays of scalars are
    wrapped."""
    flat = json.dumps(value, separators=(", ", ": "))
    if len(flat) + indent + prefix + 1 <= width or not isinstance(value, (dict, list)) or not value:
        return flat
    pad = " " * (indent + 2)
    if isinstance(value, dict):
        items = [f"{pad}{json.dumps(k)}: {dump_json(v, indent + 2, width, len(k) + 4)}"
                 for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}"
    if all(not isinstance(v, (dict, list)) for v in value):
        lines, line = [], pad
        for k, v in enumerate(value):
            cell = json.dumps(v) + ("," if k + 1 < len(value) else "")
            if len(line) + len(cell) + 1 > width and line.strip():
                lines.append(line.rstrip())
                line = pad
            line += cell + " "
        lines.append(line.rstrip())
        return "[\n" + "\n".join(lines) + "\n" + " " * indent + "]"
    items = [pad + dump_json(v, indent + 2, width) for v in value]
    return "[\n" + ",\n".join(items) + "\n" + " " * indent + "]"


def write_json(path, value):
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write(dump_json(value) + "\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else here
    srm_t, srm_f = read_srm_table(os.path.join(here, "srm_thrust.csv"))
    d = derive(srm_t, srm_f)
    write_json(os.path.join(out, "vehicle.json"), vehicle_json(d))
    write_json(os.path.join(out, "mission.json"), mission_json(d))
    for name in ("stage0", "stage1_fairing", "stage1", "stage2"):
        rows = mass_property_rows(name)
        write_mass_properties(os.path.join(out, f"mass_properties_{name}.csv"), name, rows)
        write_aero(os.path.join(out, f"aero_{name}.csv"), name)
        lo, hi = rows[0], rows[-1]
        print(f"{name}: {len(rows)} rows, mass {lo[0]:.1f} .. {hi[0]:.1f} kg, x_cg "
              f"{lo[1][0]:.4f} .. {hi[1][0]:.4f} m")
    for k in sorted(d):
        print(f"{k} = {d[k]!r}")


if __name__ == "__main__":
    main()
