#!/usr/bin/env python3
"""Writes the test robot src/test/resources/robots/meshed_arm: a six-joint Z-up arm in metres
whose links use every kind of URDF geometry the viewer reads and the fallbacks it makes:
primitives, an OBJ with its material library, a binary STL whose header starts with 'solid',
an ASCII STL in millimetres, a COLLADA visual in centimetres (a polylist of quads and 24-gons
with a normal per corner and a material) beside an STL collision, a missing mesh,
a fixed sensor link, package:// and relative names. Our own geometry: boxes and cylinders.

Run from the repository root: python3 src/test/scripts/meshed-arm.py
"""
import math
import os
import struct

ROOT = os.path.join("src", "test", "resources", "robots", "meshed_arm")


def box(sx, sy, sz, cz):
    """Twelve triangles of a box centred on (0, 0, cz), counter-clockwise from outside."""
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    corners = [(x, y, cz + z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    triangles = []
    for a, b, c, d in faces:
        triangles.append((corners[a], corners[b], corners[c]))
        triangles.append((corners[a], corners[c], corners[d]))
    return triangles


def cylinder(radius, length, cz, segments=24):
    triangles = []
    bottom, top = cz - length / 2, cz + length / 2
    for i in range(segments):
        a0 = 2 * math.pi * i / segments
        a1 = 2 * math.pi * (i + 1) / segments
        p0 = (radius * math.cos(a0), radius * math.sin(a0))
        p1 = (radius * math.cos(a1), radius * math.sin(a1))
        triangles.append(((p0[0], p0[1], bottom), (p1[0], p1[1], bottom), (p1[0], p1[1], top)))
        triangles.append(((p0[0], p0[1], bottom), (p1[0], p1[1], top), (p0[0], p0[1], top)))
        triangles.append(((0, 0, bottom), (p1[0], p1[1], bottom), (p0[0], p0[1], bottom)))
        triangles.append(((0, 0, top), (p0[0], p0[1], top), (p1[0], p1[1], top)))
    return triangles


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz = bx - ax, by - ay, bz - az
    vx, vy, vz = cx - ax, cy - ay, cz - az
    n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
    length = math.sqrt(sum(c * c for c in n)) or 1
    return tuple(c / length for c in n)


def write_binary_stl(path, triangles):
    # The header starts with 'solid', as many exporters write it: a reader must go by the size.
    header = b"solid meshed_arm binary, written by meshed-arm.py".ljust(80, b" ")
    with open(path, "wb") as f:
        f.write(header)
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", *normal(t)))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))


def write_ascii_stl(path, triangles, scale=1.0):
    with open(path, "w", newline="\n") as f:
        f.write("solid forearm\n")
        for t in triangles:
            f.write("  facet normal %g %g %g\n" % normal(t))
            f.write("    outer loop\n")
            for v in t:
                f.write("      vertex %.6f %.6f %.6f\n" % tuple(c * scale for c in v))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid forearm\n")


def write_obj(path, triangles, material_library, material):
    positions = {}
    lines = ["# shoulder of the meshed_arm test robot, written by meshed-arm.py",
             "mtllib " + material_library, "usemtl " + material]
    faces = []
    for t in triangles:
        corner = []
        for v in t:
            key = tuple(round(c, 6) for c in v)
            if key not in positions:
                positions[key] = len(positions) + 1
                lines.append("v %.6f %.6f %.6f" % key)
            corner.append(positions[key])
        faces.append("f %d %d %d" % tuple(corner))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines + faces) + "\n")


URDF = """<?xml version="1.0"?>
<!-- The meshed_arm test robot of iksolver, written by src/test/scripts/meshed-arm.py. -->
<robot name="meshed_arm">
  <material name="grey"><color rgba="0.55 0.57 0.6 1"/></material>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <link name="shoulder_link">
    <visual><geometry><mesh filename="package://meshed_arm/meshes/visual/shoulder.obj"/></geometry></visual>
    <collision><geometry><mesh filename="package://meshed_arm/meshes/collision/shoulder.stl"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.12"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="upper_arm_link">
    <visual>
      <geometry><mesh filename="../meshes/visual/upper_arm.stl"/></geometry>
      <material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>
    </visual>
  </link>
  <joint name="sensor_mount" type="fixed">
    <parent link="upper_arm_link"/><child link="sensor_link"/>
    <origin xyz="0.06 0 0.2"/>
  </joint>
  <link name="sensor_link">
    <visual>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
      <material name="green"><color rgba="0.1 0.8 0.2 1"/></material>
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <link name="forearm_link">
    <visual>
      <geometry><mesh filename="package://meshed_arm/meshes/visual/forearm_mm.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="forearm_link"/><child link="wrist_link"/>
    <origin xyz="0 0 0.35"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <link name="wrist_link">
    <visual><geometry><mesh filename="package://meshed_arm/meshes/visual/wrist.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://meshed_arm/meshes/collision/wrist.stl"/></geometry></collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="wrist_link"/><child link="hand_link"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="hand_link">
    <visual><geometry><mesh filename="package://meshed_arm/meshes/visual/missing.stl"/></geometry></visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="hand_link"/><child link="flange"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <link name="flange">
    <visual>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="red"><color rgba="0.9 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0.04"/>
  </joint>
  <link name="tool0"/>
</robot>
"""

PACKAGE = """<?xml version="1.0"?>
<package format="3">
  <name>meshed_arm</name>
  <version>0.1.0</version>
  <description>The meshed_arm test robot of iksolver.</description>
  <maintainer email="iksolver@example.org">iksolver</maintainer>
  <license>MIT</license>
</package>
"""


def write_collada_cylinder(path, radius, length, segments=24):
    """A cylinder from z = 0 to length, in centimetres, as a modelling tool exports it: shared
    vertices, a normal per corner, quads and two capping polygons in one polylist, a material."""
    cm = 100.0
    positions, normals, vcount, p = [], [], [], []
    for z in (0.0, length):
        for i in range(segments):
            a = 2 * math.pi * i / segments
            positions += [radius * cm * math.cos(a), radius * cm * math.sin(a), z * cm]
    for i in range(segments):
        a = 2 * math.pi * i / segments
        normals += [math.cos(a), math.sin(a), 0.0]
    normals += [0, 0, -1, 0, 0, 1]
    for i in range(segments):
        j = (i + 1) % segments
        vcount.append(4)
        for vertex, normal in ((i, i), (j, j), (segments + j, j), (segments + i, i)):
            p += [vertex, normal]
    vcount.append(segments)
    for i in reversed(range(segments)):
        p += [i, segments]
    vcount.append(segments)
    for i in range(segments):
        p += [segments + i, segments + 1]

    def numbers(values):
        return " ".join("%.6g" % v for v in values)

    def source(name, values):
        return f"""        <source id="wrist-{name}">
          <float_array id="wrist-{name}-array" count="{len(values)}">{numbers(values)}</float_array>
          <technique_common>
            <accessor source="#wrist-{name}-array" count="{len(values) // 3}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
"""
    with open(path, "w", newline="\n") as f:
        f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<!-- The meshed arm's wrist: a cylinder of {segments} sides, in centimetres, as a modelling tool exports it
     (shared vertices, a normal per corner, quads and two {segments}-sided caps in one polylist). -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <contributor><authoring_tool>iksolver test data</authoring_tool></contributor>
    <unit name="centimeter" meter="0.01"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_effects>
    <effect id="steel-effect">
      <profile_COMMON>
        <technique sid="common">
          <phong>
            <diffuse><color sid="diffuse">0.2 0.4 0.8 1</color></diffuse>
          </phong>
        </technique>
      </profile_COMMON>
    </effect>
  </library_effects>
  <library_materials>
    <material id="steel-material" name="steel"><instance_effect url="#steel-effect"/></material>
  </library_materials>
  <library_geometries>
    <geometry id="wrist-mesh" name="wrist">
      <mesh>
{source("positions", positions)}{source("normals", normals)}        <vertices id="wrist-vertices">
          <input semantic="POSITION" source="#wrist-positions"/>
        </vertices>
        <polylist material="steel-symbol" count="{len(vcount)}">
          <input semantic="VERTEX" source="#wrist-vertices" offset="0"/>
          <input semantic="NORMAL" source="#wrist-normals" offset="1"/>
          <vcount>{" ".join(map(str, vcount))}</vcount>
          <p>{" ".join(map(str, p))}</p>
        </polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="wrist" name="wrist">
        <instance_geometry url="#wrist-mesh">
          <bind_material>
            <technique_common>
              <instance_material symbol="steel-symbol" target="#steel-material"/>
            </technique_common>
          </bind_material>
        </instance_geometry>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


def main():
    for folder in ("urdf", "meshes/visual", "meshes/collision"):
        os.makedirs(os.path.join(ROOT, folder), exist_ok=True)
    with open(os.path.join(ROOT, "urdf", "meshed_arm.urdf"), "w", newline="\n") as f:
        f.write(URDF)
    with open(os.path.join(ROOT, "package.xml"), "w", newline="\n") as f:
        f.write(PACKAGE)
    shoulder = cylinder(0.06, 0.12, 0.06)
    write_obj(os.path.join(ROOT, "meshes", "visual", "shoulder.obj"), shoulder, "shoulder.mtl", "blue")
    with open(os.path.join(ROOT, "meshes", "visual", "shoulder.mtl"), "w", newline="\n") as f:
        f.write("newmtl blue\nKd 0.15 0.3 0.85\n")
    write_binary_stl(os.path.join(ROOT, "meshes", "collision", "shoulder.stl"), shoulder)
    write_binary_stl(os.path.join(ROOT, "meshes", "visual", "upper_arm.stl"), box(0.08, 0.08, 0.4, 0.2))
    write_ascii_stl(os.path.join(ROOT, "meshes", "visual", "forearm_mm.stl"), box(0.06, 0.06, 0.35, 0.175), 1000)
    write_binary_stl(os.path.join(ROOT, "meshes", "collision", "wrist.stl"), cylinder(0.04, 0.08, 0.04))
    write_collada_cylinder(os.path.join(ROOT, "meshes", "visual", "wrist.dae"), 0.04, 0.08)


if __name__ == "__main__":
    main()
