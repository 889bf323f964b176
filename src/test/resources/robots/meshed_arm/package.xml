<?xml version="1.0"?>
<package format="3">
  <name>meshed_arm</name>
  <version>0.1.0</version>
  <description>The meshed_arm test robot of iksolver.</description>
  <maintainer email="iksolver@example.org">iksolver</maintainer>
  <license>MIT</license>
</package>
