#!/usr/bin/env python3
"""The UR5 the original MotionBenchMaker planned with, as one flattened URDF for mbm.

usage: scripts/original-ur5.py ROBOWFLEX_RESOURCES VAMP_UR5 OUT

The original's robot (configs/robots/ur5.yaml: robowflex_resources'
ur5_robotiq_robot_limited_small_table.urdf.xacro) is a UR5 on a pedestal (`box_link`, a box of
0.4 x 0.4 x 0.9144 m under the base) with a force-torque sensor and robowflex_resources' Robotiq
85 gripper (robotiq/85_gripper). The flattened UR5 that VAMP ships (VAMP_UR5: its
resources/ur5 folder, ur5.urdf and ur5.srdf) has the same arm, links and joint names, but no
pedestal and another model of the gripper (Robotiq's own 2F-85 meshes). This script writes
OUT/ur5.urdf, OUT/ur5.srdf and OUT/ur5.yaml: VAMP's arm and sensor, the pedestal, and the
gripper expanded from ROBOWFLEX_RESOURCES/robotiq/85_gripper/urdf/robotiq_85_gripper.urdf.xacro
(prefix "", on fts_toolside at z -0.037, yaw 1.57, as the original's xacro places it), its
collision meshes copied to OUT/meshes. The gripper's joints are fixed at 0 (open), the value of
every start and goal state in the original's UR5 problems. Put OUT's parent folder on
MBM_PACKAGE_PATH (the files name package://<OUT's name>/...) and pass --robot OUT/ur5.yaml.
Why: docs/FIDELITY.md, "The UR5 the original planned with".
"""
import os
import re
import shutil
import sys


def fail(msg):
    sys.stderr.write("original-ur5.py: " + msg + "\n")
    sys.exit(2)


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        fail("%s: cannot read (%s)" % (path, e.strerror))


def main():
    if len(sys.argv) != 4:
        sys.stderr.write(__doc__)
        sys.exit(2)
    rw, vamp, out = sys.argv[1:]
    package = os.path.basename(os.path.normpath(out))
    xacro_file = os.path.join(rw, "robotiq/85_gripper/urdf/robotiq_85_gripper.urdf.xacro")
    xacro = read(xacro_file)
    arm = read(os.path.join(vamp, "ur5.urdf"))
    srdf = read(os.path.join(vamp, "ur5.srdf"))

    # The gripper macro's body, its parameters bound as the original's robot binds them.
    m = re.search(r'<xacro:macro name="robotiq_85_gripper"[^>]*>(.*?)</xacro:macro>', xacro, re.S)
    if not m:
        fail(xacro_file + ": no robotiq_85_gripper macro")
    pi = re.search(r'<xacro:property name="pi" value="([^"]+)"', xacro)
    body = m.group(1)
    for pattern in (r"<gazebo.*?</gazebo>", r"<xacro:mimic_joint_plugin_gazebo.*?/>",
                    r"<xacro:robotiq_85_gripper_transmission.*?/>", r"<visual>.*?</visual>",
                    r"<inertial>.*?</inertial>", r"<mimic[^>]*/>", r"<axis[^>]*/>", r"<limit[^>]*/>",
                    r"<dynamics[^>]*/>"):
        body = re.sub(pattern, "", body, flags=re.S)
    body = body.replace("${prefix}", "").replace("${parent}", "fts_toolside")
    body = body.replace("${pi}", pi.group(1) if pi else "3.14159")
    body = body.replace('<xacro:insert_block name="origin"/>', '<origin xyz="0.0 0.0 -0.037" rpy="0.0 0.0 1.57"/>')
    body = re.sub(r'type="(revolute|continuous|prismatic)"', 'type="fixed"', body)
    meshes = sorted(set(re.findall(r'filename="package://robowflex_resources/([^"]+)"', body)))
    for rel in meshes:
        body = body.replace("package://robowflex_resources/" + rel,
                            "package://%s/meshes/%s" % (package, os.path.basename(rel)))
    if "xacro:" in body or "${" in body:
        fail(xacro_file + ": the gripper macro uses xacro this script does not expand")

    # VAMP's arm up to its gripper, the pedestal under the base.
    cut = arm.find('<link name="robotiq_85_base_link">')
    base = arm.find('<joint name="offset_joint"')
    if cut < 0 or base < 0 or "robotiq_85" in arm[:cut]:
        fail(os.path.join(vamp, "ur5.urdf") + ": not VAMP's flattened UR5 (offset_joint, then the gripper last)")
    pedestal = """  <link name="box_link">
    <collision>
      <geometry>
        <box size="0.4 0.4 0.9144"/>
      </geometry>
    </collision>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="offset_link"/>
    <child link="box_link"/>
    <origin xyz="0.0 0.0 0.4572" rpy="0.0 0.0 0.0"/>
  </joint>
"""
    urdf = arm[:base] + pedestal + arm[base:cut] + body + "\n</robot>\n"

    # The SRDF's pairs, and the pedestal against the base and shoulder (the original's).
    first = srdf.find("<disable_collisions")
    if first < 0:
        fail(os.path.join(vamp, "ur5.srdf") + ": no disable_collisions")
    extra = ('<disable_collisions link1="base_link" link2="box_link" reason="Adjacent"/>\n  '
             '<disable_collisions link1="box_link" link2="shoulder_link" reason="Adjacent"/>\n  ')
    srdf = srdf[:first] + extra + srdf[first:]

    os.makedirs(os.path.join(out, "meshes"), exist_ok=True)
    for rel in meshes:
        src = os.path.join(rw, rel)
        if not os.path.exists(src):
            fail(src + ": no such mesh")
        shutil.copyfile(src, os.path.join(out, "meshes", os.path.basename(rel)))
    for name, text in (("ur5.urdf", urdf), ("ur5.srdf", srdf)):
        tmp = os.path.join(out, name + ".tmp")
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, os.path.join(out, name))
    yaml = """# The original's UR5 (scripts/original-ur5.py): VAMP's arm, the pedestal, robowflex's Robotiq 85.
urdf: package://%s/ur5.urdf
srdf: package://%s/ur5.srdf
kinematics: package://robowflex_resources/ur/config/ur5/kinematics.yaml
limits: package://robowflex_resources/ur/config/ur5/joint_limits.yaml
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.57, -1.5707, 0.0, -1.5707, -1.57, 3.14]
""" % (package, package)
    tmp = os.path.join(out, "ur5.yaml.tmp")
    with open(tmp, "w") as f:
        f.write(yaml)
    os.replace(tmp, os.path.join(out, "ur5.yaml"))
    print("%s: the original's UR5 (%d gripper meshes); add %s to MBM_PACKAGE_PATH"
          % (os.path.join(out, "ur5.yaml"), len(meshes), os.path.dirname(os.path.abspath(out))))


if __name__ == "__main__":
    main()
