"""The IIT CoMan humanoid as an :class:`mbs.Model`: 23 joints on a six-joint floating base.

Every number below is copied from the project's CoMan specification (``spec/coman.md``
and ``spec/coman_params.json``, shared design folder, not part of this repository),
which itself took them from the public IIT URDF:

* [U]/[G] ``ADVRHumanoids/iit-coman-ros-pkg`` xacro @ a16270bc, as flattened in
  ``corlab/cogimon-gazebo-models`` ``iit-coman/model.urdf`` @ 90e4522b
  (``iit-coman-no-forearms/model.urdf`` for the 23-DOF forearm);
* [D] ``HDallali/CoManRobotranSimulator`` @ 6b3cc1b9 (Robotran model received from IIT);
* [H] ``TimotheeHabra/coman_robotran`` @ 45eed29e (Robotran model, foot outline).

Conventions (spec section 3)
----------------------------
x forward, y left, z up; in the zero pose every body frame is parallel to the Waist
frame. A body frame is the URDF link frame (at the parent joint), so masses, centres of
mass and inertias (about the CoM, URDF order ixx ixy ixz iyy iyz izz) are used as they
are. Each URDF revolute joint becomes one elementary joint of mbs: axis (1,0,0) -> R1,
(0,1,0) -> R2, (0,0,1) -> R3. **All 29 URDF axes are positive unit axes** (no -x/-y/-z
axis in the spec), so q of every joint is the robot's own joint angle with the robot's
sign (spec 3: negative HipSag = leg forward, positive KneeSag = knee flexion, negative
Elbj = elbow flexion, positive WaistSag = trunk forward). Should a negative axis ever
appear, :func:`_axis_joint` refuses it rather than silently flipping the sign.

The one axis that is not along a frame axis is WaistLat: (cos 20 deg, 0, sin 20 deg), the
roll axis tilted 20 deg up toward the front [U] (spec 4.2, 13: keep the URDF tilt; both
Robotran models use a plain x axis). It is built as the chain
``R2(-20 deg, frozen)  R1(q_WaistLat)  R2(+20 deg, frozen)``: the first frozen rotation
turns the x axis onto the tilted axis, the second one turns the frame back so the DWL
body frame stays parallel to the Waist frame at q = 0 (as in the URDF). The frozen joints
are 'locked' with their angle as q0 and every model is built with ``freeze_locked=True``
so they never become coordinates. The IMU mounting rotation (rpy = (pi/2, 0, pi/2) [U])
is done the same way on a small ``imu_link`` body: R3(pi/2) then R1(pi/2) (URDF
R = Rz(yaw) Ry(pitch) Rx(roll)), so the sensor orientation of point ``imu`` is the
IMU's axes.

Coordinate order (q)
--------------------
The Robotran order of [D]/[H] (spec 12, minus one): FB_T1 FB_T2 FB_T3 FB_R1 FB_R2 FB_R3,
right leg (HipSag HipLat HipYaw KneeSag AnkLat AnkSag), left leg, waist (WaistLat
WaistSag WaistYaw), right arm (ShSag ShLat ShYaw Elbj), left arm. The floating base is
translations along the ground x, y, z, then rotations about x, y, z of the moving frame
(Robotran's floating base, report 2.1.2), between the ground and the Waist origin (the
midpoint of the two HipSag centres, on the hip pitch axis line).

Modelling choices where the sources disagree (each also noted at the number)
---------------------------------------------------------------------------
* Body set (``forearms``): ``"none"`` (default) is IIT's own 23-DOF URDF variant
  (``no_forearms.urdf.xacro``): a light fixed 0.263 kg forearm on each elbow, total
  28.893 kg. It is the closest to the report, whose robot is the 23-DOF CoMan without
  hands (report 2.1.1) and whose dynamic scaling uses 28.3 kg (report 6.1; the bare 23
  link bodies of the URDF weigh 28.37 kg). ``"locked"`` keeps the URDF forearm bodies
  (ForearmPlate, Wrj1, Wrj2 locked at 0 and frozen; no 0.3 kg SoftHand placeholders):
  30.864 kg, the spec's section 15 recommendation for "about 31 kg".
* DWL/DWS inertial data (``waist_links``): the URDF hangs 0.546 kg (CoM 3.3 cm up) on DWL,
  the body after WaistLat, and 0.754 kg on DWS; the Robotran models [D][H] swap them.
  Default ``"robotran"``: the body that reaches up to the yaw joint (DWS, after
  WaistSag) carries the CoM 3.3 cm up, physically more plausible (spec 13) and what the
  report's simulator used. Both share an origin, so the zero-pose totals are identical.
* Sole: plane 0.09 m below the ankle [U] (not 0.0793 [D] or 0.100 [H]); contact
  rectangle heel x = -0.06, ball (toe edge) x = +0.13, y = +/-0.045 [D][H] (not the URDF
  box -0.07..0.13, +/-0.05), i.e. the ~19 cm foot of the report (spec 8, 15).
* Shoulder and arm offsets: URDF values (not the Robotran ones, 2.3 mm apart, spec 13).
* Neck rope anchors: no source gives them [EST], see :data:`NECK_ANCHOR`.
"""
from __future__ import annotations

import math

import numpy as np

from mbs.model import GROUND, Joint, Model

# ---------------------------------------------------------------------------------------
# Data tables (copied from spec/coman_params.json; do not load that file at run time)
# ---------------------------------------------------------------------------------------

#: Link inertial data: name -> (mass [kg], CoM in the link frame [m],
#: inertia about the CoM, link axes, (ixx, ixy, ixz, iyy, iyz, izz) [kg m^2]).
#: Source: [G] iit-coman/model.urdf <inertial> = [U] xacro (spec 6, coman_params.json
#: "links"). Left and right are copied separately (the URDF is mirrored to ~1e-10, not
#: exactly).
LINKS = {
    # pelvis, root of the tree [G]
    "Waist": (1.8008695, (-0.026391145, -0.00058216364, 0.052632312), (0.0051032982, -5.7170981e-05, 0.0016920543, 0.006241636, 1.7225949e-05, 0.0024517762)),
    # waist links [G]; which body carries which of these two is WAIST_LINKS below
    "DWL": (0.54588774, (0.00042999707, -0.0097650317, 0.033011157), (0.00097126578, -7.2101244e-07, 1.1440119e-06, 0.00074686706, -0.00017450917, 0.00062196235)),
    "DWS": (0.75398402, (-0.0021273416, 0.0033575235, -0.0010076896), (0.00034093348, -6.2120042e-06, -1.3863473e-06, 0.00039581916, 1.443019e-06, 0.00037449753)),
    # trunk (PC104, battery, shoulder motors) [G]
    "DWYTorso": (6.3617175, (-0.0358501, 1.8286043e-05, 0.117557148), (0.034089342, -9.8308572e-06, -0.0007564929, 0.030117357, 6.2443771e-06, 0.025296582)),
    # right leg [G]
    "RHipMot": (0.89258227, (-0.0003269678, -0.023587321, -0.00026496509), (0.00047672294, -3.9936567e-06, -2.4802574e-06, 0.0005458038, -3.3389575e-06, 0.0005126859)),
    "RThighUpLeg": (1.0246101, (0.0012591632, -0.016896372, -0.058903336), (0.0009165719, -1.4449904e-06, -1.6685011e-05, 0.00104849584, 2.5492874e-05, 0.00068637197)),
    "RThighLowLeg": (1.7001134, (0.00098720058, 0.00067037262, -0.075716843), (0.0038979546, 1.7802399e-06, 2.6403262e-05, 0.0039360845, 4.522711e-05, 0.00090218711)),
    "RLowLeg": (1.4098179, (0.0024612666, -0.0053099614, -0.08598948), (0.0040604004, 1.1227206e-05, 1.2260973e-05, 0.004005652855, 0.00051899176, 0.0012414054)),
    "RFootmot": (0.72992131, (0.00088067281, -0.00092224881, 0.00023038476), (0.00032034425, 7.6346303e-06, 2.5430158e-07, 0.00036584358, -3.6889276e-06, 0.00036065156)),
    "RFoot": (0.66646684, (0.00969210464, -0.0090460227, -0.043062308), (0.0012944808, -9.2387693e-05, 0.00020080105, 0.0015851846, 0.00027599327, 0.0013326766)),
    # left leg [G]
    "LHipMot": (0.89258227, (-0.0003269678, 0.023587321, -0.00026496509), (0.00047672294, 3.9936567e-06, -2.4802574e-06, 0.0005458038, 3.3389575e-06, 0.0005126859)),
    "LThighUpLeg": (1.0246101, (0.0012591632, 0.016896372, -0.058903336), (0.0009165719, 1.4449904e-06, -1.6685011e-05, 0.00104849584, -2.5492874e-05, 0.00068637197)),
    "LThighLowLeg": (1.7001134, (0.00098720058, -0.00067037262, -0.075716843), (0.0038979546, -1.7802399e-06, 2.6403262e-05, 0.0039360845, -4.522711e-05, 0.00090218711)),
    "LLowLeg": (1.4098179, (0.0024612666, 0.0053099614, -0.085989484), (0.0040604004, -1.1227206e-05, 1.2260973e-05, 0.004005652855, -0.00051899176, 0.0012414054)),
    "LFootmot": (0.72992131, (0.00088067281, 0.00092224881, 0.00023038476), (0.00032034425, -7.6346303e-06, 2.5430158e-07, 0.00036584358, 3.6889276e-06, 0.00036065156)),
    "LFoot": (0.66646684, (0.0096921046, 0.0090460227, -0.043062308), (0.0012944808, 9.2387693e-05, 0.00020080105, 0.0015851846, -0.00027599327, 0.0013326766)),
    # right arm [G]
    "RShp": (0.56782202, (0.0099500565, -0.038682024, 0.00016446924), (0.00078337456, 0.00019035768, -3.0037676e-06, 0.00063399921, 4.3840774e-06, 0.001008054)),
    "RShr": (0.77683752, (-0.0038936743, 2.2022151e-06, -0.0048616005), (0.00045812904, -2.4111086e-07, 9.2521185e-06, 0.00043089204, -4.721695e-07, 0.00034174855)),
    "RShy": (1.0462304, (0.0022714213, -0.0071091517, -0.057455221), (0.0030934574, 6.6702837e-05, 0.00030222291, 0.0029181573, -0.00052663661, 0.00080830389)),
    "RElb": (0.63306933, (-0.00065553403, -0.00093464748, -0.00093101289), (0.00022599075, -2.637647e-07, -9.8007285e-06, 0.00027781302, -2.0435288e-06, 0.00021878992)),
    # left arm [G]
    "LShp": (0.56782202, (0.0099500565, 0.038682024, 0.00016446924), (0.00078337456, -0.00019035768, -3.0037676e-06, 0.00063399921, -4.3840774e-06, 0.001008054)),
    "LShr": (0.77683752, (-0.0038936743, -2.2022151e-06, -0.0048616005), (0.00045812904, 2.4111086e-07, 9.2521185e-06, 0.00043089204, 4.721695e-07, 0.00034174855)),
    "LShy": (1.0462304, (0.0022714213, 0.0071091517, -0.057455221), (0.0030934574, -6.6702837e-05, 0.00030222291, 0.0029181573, 0.00052663661, 0.00080830389)),
    "LElb": (0.63306933, (-0.00065553403, 0.00093464748, -0.00093101289), (0.00022599075, 2.637647e-07, -9.8007285e-06, 0.00027781302, 2.0435288e-06, 0.00021878992)),
    # IMU dummy link of the URDF (10 g, included in the spec's mass totals) [U sensors/imu]
    "imu_link": (0.01, (0.0, 0.0, 0.0), (1e-06, 0.0, 0.0, 1e-06, 0.0, 1e-06)),
}

#: forearms="locked": URDF forearm bodies [G] iit-coman/model.urdf. The xacro itself flags
#: these inertias as placeholders (spec 6, [EST-U]); masses match [D].
FOREARM_LINKS = {
    "RForearm": (0.93351655, (0.0, 0.0, -0.0282), (0.001, 0.0, 0.0, 0.001, 0.0, 0.001)),
    "RWrMot2": (0.26070556, (0.0, 0.0, 0.0), (0.000132, 0.0, 0.0, 0.000132, 0.0, 5.213e-05)),
    "RWrMot3": (0.054007518, (0.0, 0.0, 0.0), (2.16e-05, 0.0, 0.0, 2.16e-05, 0.0, 2.16e-05)),
    "LForearm": (0.93351655, (0.0, 0.0, -0.0282), (0.001, 0.0, 0.0, 0.001, 0.0, 0.001)),
    "LWrMot2": (0.26070556, (0.0, 0.0, 0.0), (0.000132, 0.0, 0.0, 0.000132, 0.0, 5.213e-05)),
    "LWrMot3": (0.054007518, (0.0, 0.0, 0.0), (2.16e-05, 0.0, 0.0, 2.16e-05, 0.0, 2.16e-05)),
}
#: forearms="locked": ForearmPlate, Wrj1, Wrj2 (locked at 0, frozen) [G] joint origins.
FOREARM_JOINTS = [
    # (joint, parent, child, origin xyz in parent [m], axis)
    ("RForearmPlate", "RElb", "RForearm", (-0.015, 0.0, -0.1078), (0.0, 0.0, 1.0)),
    ("RWrj1", "RForearm", "RWrMot2", (0.0, 0.0, -0.08688), (0.0, 1.0, 0.0)),
    ("RWrj2", "RWrMot2", "RWrMot3", (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),
    ("LForearmPlate", "LElb", "LForearm", (-0.015, 0.0, -0.1078), (0.0, 0.0, 1.0)),
    ("LWrj1", "LForearm", "LWrMot2", (0.0, 0.0, -0.08688), (0.0, 1.0, 0.0)),
    ("LWrj2", "LWrMot2", "LWrMot3", (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),
]

#: forearms="none": the fixed light forearm of [U] no_forearms.urdf.xacro (spec 4.2 notes,
#: 6 quality notes; coman_params.json "variant_no_forearms"): body fixed to the elbow at
#: (-0.015, 0, -0.05), 0.263 kg, CoM (0, 0, -0.085), inertia diag(6.913e-4, 6.913e-4, 4.0425e-5).
NO_FOREARM = {
    "RForearm": ("RElb", (-0.015, 0.0, -0.05), 0.263, (0.0, 0.0, -0.085), (0.0006913, 0.0, 0.0, 0.0006913, 0.0, 4.0425e-05)),
    "LForearm": ("LElb", (-0.015, 0.0, -0.05), 0.263, (0.0, 0.0, -0.085), (0.0006913, 0.0, 0.0, 0.0006913, 0.0, 4.0425e-05)),
}

#: The 23 core joints in q order (Robotran order of [D]/[H], spec 12):
#: (joint, parent, child, origin xyz in parent [m], axis in parent, lower, upper [rad]).
#: Source: [G] <joint> origin/axis/limit = spec 4.2 table.
JOINTS = [
    ("RHipSag", "Waist", "RHipMot", (0.0, -0.023, 0.0), (0.0, 1.0, 0.0), -1.9199, 0.7854),
    ("RHipLat", "RHipMot", "RThighUpLeg", (0.0, -0.0496, 0.0), (1.0, 0.0, 0.0), -1.0472, 0.4363),
    ("RHipYaw", "RThighUpLeg", "RThighLowLeg", (0.0, 0.0, -0.1024), (0.0, 0.0, 1.0), -0.8727, 0.8727),
    ("RKneeSag", "RThighLowLeg", "RLowLeg", (0.0, 0.0, -0.1234), (0.0, 1.0, 0.0), -0.1745, 1.9199),
    ("RAnkLat", "RLowLeg", "RFootmot", (0.0, 0.0, -0.201), (1.0, 0.0, 0.0), -0.6109, 0.6109),
    ("RAnkSag", "RFootmot", "RFoot", (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), -1.2217, 1.2217),
    ("LHipSag", "Waist", "LHipMot", (0.0, 0.023, 0.0), (0.0, 1.0, 0.0), -1.9199, 0.7854),
    ("LHipLat", "LHipMot", "LThighUpLeg", (0.0, 0.0496, 0.0), (1.0, 0.0, 0.0), -0.4363, 1.0472),
    ("LHipYaw", "LThighUpLeg", "LThighLowLeg", (0.0, 0.0, -0.1024), (0.0, 0.0, 1.0), -0.8727, 0.8727),
    ("LKneeSag", "LThighLowLeg", "LLowLeg", (0.0, 0.0, -0.1234), (0.0, 1.0, 0.0), -0.1745, 1.9199),
    ("LAnkLat", "LLowLeg", "LFootmot", (0.0, 0.0, -0.201), (1.0, 0.0, 0.0), -0.6109, 0.6109),
    ("LAnkSag", "LFootmot", "LFoot", (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), -1.2217, 1.2217),
    # WaistLat axis (cos 20 deg, 0, sin 20 deg) [U] (Robotran [D][H]: plain x); see module doc.
    # Its origin x = 0.020281504 is the report's "2 cm" trunk-leg offset (spec 14).
    ("WaistLat", "Waist", "DWL", (0.020281504, 0.0, 0.11912053), (0.93969262078, 0.0, 0.34202014332), -0.5236, 0.5235),
    ("WaistSag", "DWL", "DWS", (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), -0.3491, 0.8727),
    ("WaistYaw", "DWS", "DWYTorso", (0.0, 0.0, 0.04749999), (0.0, 0.0, 1.0), -1.3963, 1.3962),
    ("RShSag", "DWYTorso", "RShp", (-0.014976504, -0.0825, 0.15770847), (0.0, 1.0, 0.0), -3.4034, 1.6581),
    ("RShLat", "RShp", "RShr", (0.0, -0.0733, 0.0), (1.0, 0.0, 0.0), -2.094, 0.31415),
    ("RShYaw", "RShr", "RShy", (0.0, 0.0, -0.04480847), (0.0, 0.0, 1.0), -1.5708, 1.5708),
    ("RElbj", "RShy", "RElb", (0.015, 0.0, -0.13519153), (0.0, 1.0, 0.0), -2.3562, 0.0),
    ("LShSag", "DWYTorso", "LShp", (-0.014976504, 0.0825, 0.15770847), (0.0, 1.0, 0.0), -3.4034, 1.6581),
    ("LShLat", "LShp", "LShr", (0.0, 0.0733, 0.0), (1.0, 0.0, 0.0), -0.31415, 2.094),
    ("LShYaw", "LShr", "LShy", (0.0, 0.0, -0.04480847), (0.0, 0.0, 1.0), -1.5708, 1.5708),
    ("LElbj", "LShy", "LElb", (0.015, 0.0, -0.13519153), (0.0, 1.0, 0.0), -2.3562, 0.0),
]

#: 20 deg tilt of the WaistLat axis, from its URDF axis (0.93969262, 0, 0.34202014) [U].
WAIST_LAT_TILT = math.atan2(0.34202014332, 0.93969262078)

#: The six floating-base joints between the ground and the Waist (report 2.1.2; Robotran
#: q 1-6 of [D], spec 12).
FLOATING_BASE = [("FB_T1", "T1"), ("FB_T2", "T2"), ("FB_T3", "T3"),
                 ("FB_R1", "R1"), ("FB_R2", "R2"), ("FB_R3", "R3")]

#: Joint groups.
LEG_JOINTS = [j[0] for j in JOINTS[:12]]
WAIST_JOINTS = ["WaistLat", "WaistSag", "WaistYaw"]
ARM_JOINTS = [j[0] for j in JOINTS[15:]]
SAGITTAL_LEG_JOINTS = ["RHipSag", "RKneeSag", "RAnkSag", "LHipSag", "LKneeSag", "LAnkSag"]
CORE_JOINTS = [j[0] for j in JOINTS]
JOINT_LIMITS = {j[0]: (j[5], j[6]) for j in JOINTS}  # URDF position limits [U] (spec 7.1)

# ---- foot (spec 8, 15) --------------------------------------------------------------
#: Ankle centre to sole plane [m]: 0.09 [U] current URDF, used by the IIT software;
#: [D] 0.0793, [H] 0.100 (spec 8; a modelling uncertainty).
SOLE_DEPTH = 0.09
#: Heel (back edge) x from the ankle [m]: -0.06 [D][H] (URDF box: -0.07); report ~19 cm foot.
HEEL_X = -0.06
#: Ball / toe (front edge) x from the ankle [m]: +0.13 [U][D] ([H] 0.12986).
BALL_X = 0.13
#: Half width of the contact rectangle [m]: 0.045 [D][H] (URDF box: 0.05).
SOLE_HALF_WIDTH = 0.045
#: Foot F/T sensor 0.065 m straight below the ankle, axes of the foot [U] (spec 9).
FOOT_FT_Z = -0.065
#: IMU on the Waist: xyz (-0.072, -0.0068, 0.044) m, rpy (pi/2, 0, pi/2) [U] (spec 9;
#: the rpy changed three times in the URDF history; position never changed).
IMU_XYZ = (-0.072, -0.0068, 0.044)
IMU_RPY = (math.pi / 2, 0.0, math.pi / 2)
#: Torso frame (shoulder line) in DWYTorso [U] torso_joint (spec 4.3).
TORSO_FRAME = (-0.014976504, 0.0, 0.15770847)
#: Neck rope anchors on DWYTorso [EST, no source]: 5 cm above the shoulder line
#: (gaze frame is 10 cm above it), 5 cm each side of the mid-plane; x is set at build time
#: directly above the whole-body centre of mass at home (so the robot hangs upright by
#: the two ropes of the SkyWalker, report 7.1, fig 7.1/7.2). (dz, half spacing) [m]:
NECK_ANCHOR = (0.05, 0.05)

#: Home posture [rad]: the report starts every run "motionless upright, i.e. in home
#: position" (report 3.2.1, 5.3.2) and gives no joint angles, so home = the URDF zero pose
#: (legs straight, arms down). Missing joints are 0.
HOME = {name: 0.0 for name in CORE_JOINTS}

#: Zero-pose heights derived from the tables (checked in tests/coman against spec 5):
#: hip axis above the sole = 0.1024 + 0.1234 + 0.201 + SOLE_DEPTH = 0.5168 m.
HIP_HEIGHT = 0.1024 + 0.1234 + 0.201 + SOLE_DEPTH


def _axis_joint(name, axis, q0=0.0, nature="independent"):
    """Elementary joint for a positive unit axis (the spec's axes are all positive)."""
    ax = np.asarray(axis, dtype=float)
    k = int(np.argmax(np.abs(ax)))
    if not np.allclose(np.abs(ax), np.eye(3)[k]):
        raise ValueError(f"joint {name}: axis {axis} is not along a frame axis")
    if ax[k] < 0:
        raise ValueError(f"joint {name}: negative axis {axis}; flip the sign convention "
                         "explicitly (frozen R(pi) before/after) instead of silently")
    return Joint(name, f"R{k + 1}", nature, q0)


def whole_body_com(model: Model):
    """Total mass and CoM [m] of `model` at the zero pose of all joints, in the Waist frame.

    Computed from the description data only (independent of the generated code), with
    every coordinate at 0 and frozen joints at their q0 (see :func:`zero_pose_frames`).
    """
    origin, rot = zero_pose_frames(model)
    m = sum(b.mass for b in model.bodies)
    c = sum(b.mass * (origin[b.name] + rot[b.name] @ b.com) for b in model.bodies) / m
    return m, c


def _rot(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def zero_pose_frames(model: Model):
    """{body: origin}, {body: axes} of every body frame in the Waist frame, with all
    coordinates at 0 and frozen joints at their q0 (the Waist is put at the origin)."""
    origin, rot = {}, {}
    for b in model.ordered_bodies():
        if b.parent == GROUND:
            o, R = np.zeros(3), np.eye(3)  # the floating base is at 0: Waist = ground
        else:
            o, R = origin[b.parent].copy(), rot[b.parent].copy()
        o = o + R @ b.anchor
        for j in b.joints:
            frozen = model.is_frozen(j)
            if j.type[0] == "R":
                if frozen:
                    R = R @ _rot(j.axis, j.q0)
            elif frozen:
                o = o + R[:, j.axis] * j.q0
        if b.parent == GROUND:
            o, R = np.zeros(3), np.eye(3)
        origin[b.name], rot[b.name] = o, R
    return origin, rot


def composite_inertia(model: Model, point=(0.0, 0.0, 0.0)):
    """Whole-body inertia tensor [kg m^2] about `point` (Waist frame), zero pose."""
    origin, rot = zero_pose_frames(model)
    p = np.asarray(point, float)
    total = np.zeros((3, 3))
    for b in model.bodies:
        R = rot[b.name]
        r = origin[b.name] + R @ b.com - p
        total += R @ b.inertia @ R.T + b.mass * (r @ r * np.eye(3) - np.outer(r, r))
    return total


def build_coman(name="coman", forearms="none", waist_links="robotran", home=None,
                free=None, base_q0=None) -> Model:
    """The CoMan description: 23 joints on a six-joint floating base.

    name: model name (the registry key).
    forearms: "none" (default, [U] no_forearms variant, 28.893 kg, closest to the report's
        28.3 kg) or "locked" ([U] forearm bodies with ForearmPlate/Wrj1/Wrj2 locked at 0 and
        frozen, no hands: 30.864 kg, spec 15). See the module docstring.
    waist_links: "robotran" (default: 0.754 kg on DWL, 0.546 kg with CoM 3.3 cm up on DWS,
        as [D][H]) or "urdf" (the other way round, as [U]).
    home: {joint: angle} overriding :data:`HOME` (q0 of the joints; locked joints are held
        there).
    free: joint names (floating base included) that stay independent coordinates; every
        other joint is 'locked' at its home value and frozen at generation. None = all 29.
    base_q0: {FB_T1..FB_R3: value}; default: standing with the soles on the ground
        (FB_T3 = HIP_HEIGHT = 0.5168 m), everything else 0.

    Frozen helper joints (never coordinates): WaistLat_tilt_in / WaistLat_tilt_out (the 20 deg
    WaistLat tilt), imu_rz / imu_rx (IMU mounting rotation), and with forearms="locked"
    the six forearm and wrist joints. The model always has freeze_locked=True.
    """
    if forearms not in ("none", "locked"):
        raise ValueError("forearms must be 'none' or 'locked'")
    if waist_links not in ("robotran", "urdf"):
        raise ValueError("waist_links must be 'robotran' or 'urdf'")
    q_home = dict(HOME)
    q_home.update(home or {})
    q_base = {"FB_T1": 0.0, "FB_T2": 0.0, "FB_T3": HIP_HEIGHT,
              "FB_R1": 0.0, "FB_R2": 0.0, "FB_R3": 0.0}
    q_base.update(base_q0 or {})
    q_home.update(q_base)
    all_joints = [n for n, _ in FLOATING_BASE] + CORE_JOINTS
    free = set(all_joints if free is None else free)
    unknown = free - set(all_joints)
    if unknown:
        raise ValueError(f"unknown joints in free: {sorted(unknown)}")

    def nature(joint):
        return "independent" if joint in free else "locked"

    links = dict(LINKS)
    if waist_links == "robotran":  # [D][H] swap the two waist links' inertial data (spec 13)
        links["DWL"], links["DWS"] = LINKS["DWS"], LINKS["DWL"]

    model = Model(name, freeze_locked=True)

    def add(body, parent, anchor, joints):
        mass, com, inertia = links[body]
        model.add_body(body, parent, joints, anchor, mass, com, inertia)

    add("Waist", GROUND, (0, 0, 0),
        [Joint(n, t, nature(n), q_home[n]) for n, t in FLOATING_BASE])
    for jname, parent, child, xyz, axis, _lo, _hi in JOINTS:
        if jname == "WaistLat" and (jname in free or q_home[jname] != 0.0):
            # R2(-20 deg) turns x onto (cos20, 0, sin20); R2(+20 deg) turns the frame back.
            # (Frozen at 0 the three rotations are the identity, and a single R1 is used:
            # mbs does not round the product R2(-a) R2(a) back to exactly I, which would
            # leave 1e-17 / 1.0000000000000002 coefficients in the generated code.)
            joints = [Joint("WaistLat_tilt_in", "R2", "locked", -WAIST_LAT_TILT),
                      Joint("WaistLat", "R1", nature(jname), q_home[jname]),
                      Joint("WaistLat_tilt_out", "R2", "locked", WAIST_LAT_TILT)]
        elif jname == "WaistLat":  # locked at 0: the tilted axis does not matter
            joints = [Joint(jname, "R1", nature(jname), 0.0)]
        else:
            joints = [_axis_joint(jname, axis, q_home[jname], nature(jname))]
        add(child, parent, xyz, joints)
    # IMU dummy link on the Waist, rotated by rpy = (pi/2, 0, pi/2): R = Rz(pi/2) Rx(pi/2).
    add("imu_link", "Waist", IMU_XYZ,
        [Joint("imu_rz", "R3", "locked", IMU_RPY[2]), Joint("imu_rx", "R1", "locked", IMU_RPY[0])])
    if forearms == "locked":
        for body, data in FOREARM_LINKS.items():
            links[body] = data
        for jname, parent, child, xyz, axis in FOREARM_JOINTS:
            add(child, parent, xyz, [_axis_joint(jname, axis, 0.0, "locked")])
    else:
        for body, (parent, xyz, mass, com, inertia) in NO_FOREARM.items():
            model.add_body(body, parent, [], xyz, mass, com, inertia)
    _add_points(model, forearms)
    return model


def _add_points(model: Model, forearms: str):
    """Named points (see :data:`POINTS_DOC`)."""
    z = -SOLE_DEPTH
    for side, foot in (("r", "RFoot"), ("l", "LFoot")):
        model.add_point(f"{side}_heel", foot, (HEEL_X, 0.0, z))
        model.add_point(f"{side}_ball", foot, (BALL_X, 0.0, z))
        model.add_point(f"{side}_sole_front_left", foot, (BALL_X, SOLE_HALF_WIDTH, z))
        model.add_point(f"{side}_sole_front_right", foot, (BALL_X, -SOLE_HALF_WIDTH, z))
        model.add_point(f"{side}_sole_back_left", foot, (HEEL_X, SOLE_HALF_WIDTH, z))
        model.add_point(f"{side}_sole_back_right", foot, (HEEL_X, -SOLE_HALF_WIDTH, z))
        model.add_point(f"{side}_sole", foot, (0.0, 0.0, z))
        model.add_point(f"{side}_leg_ft", foot, (0.0, 0.0, FOOT_FT_Z))
        model.add_point(f"{side}_ankle", foot, (0.0, 0.0, 0.0))
    for side, sign, thigh in (("r", -1.0, "RThighUpLeg"), ("l", 1.0, "LThighUpLeg")):
        model.add_point(f"{side}_hip", thigh, (0.0, 0.0, 0.0))  # spherical hip centre
    model.add_point("hip_centre", "Waist", (0.0, 0.0, 0.0))
    model.add_point("imu", "imu_link", (0.0, 0.0, 0.0))
    # Trunk centre of mass: the CoM of the trunk body DWYTorso (6.36 kg) [G], a point fixed
    # on that body. Geyer's trunk angle is that of the line from the hip centre to the
    # trunk CoM (report 6.2). At the zero pose this point is 0.0156 m behind and 0.284 m
    # above hip_centre, i.e. 3.14 deg behind the vertical; the report quotes a 3.77 deg
    # shift for its own (unpublished) model. Alternatives checked: upper body with arms
    # 0.2-0.6 deg, pelvis + waist + trunk 3.35 deg; none gives 3.77 deg exactly.
    model.add_point("trunk_com", "DWYTorso", model.body("DWYTorso").com)
    com_x = whole_body_com(model)[1][0]
    dz, half = NECK_ANCHOR
    torso_x = zero_pose_frames(model)[0]["DWYTorso"][0]
    anchor_x = com_x - torso_x  # in DWYTorso: directly above the whole-body CoM at home
    model.add_point("r_neck", "DWYTorso", (anchor_x, -half, TORSO_FRAME[2] + dz))
    model.add_point("l_neck", "DWYTorso", (anchor_x, half, TORSO_FRAME[2] + dz))


POINTS_DOC = """
Per foot (prefix r_ / l_, on RFoot / LFoot, foot frame = ankle centre):
  heel (-0.06, 0, -0.09), ball (0.13, 0, -0.09)            sagittal contact (report 4.3.1)
  sole_front_left/right (0.13, +/-0.045, -0.09), sole_back_left/right (-0.06, +/-0.045, -0.09)
  sole (0, 0, -0.09), leg_ft (0, 0, -0.065) F/T sensor, ankle (0, 0, 0)
r_hip / l_hip: hip centres (on the thigh, (0, -/+0.0726, 0) from the Waist at zero pose)
hip_centre: Waist origin, midpoint of the hip pitch axes ("attachment point of the legs")
imu: IMU on the Waist, axes of the IMU (rpy (pi/2, 0, pi/2))
trunk_com: CoM of the trunk body DWYTorso (fixed on it)
r_neck / l_neck: SkyWalker rope anchors on DWYTorso [EST]
"""
