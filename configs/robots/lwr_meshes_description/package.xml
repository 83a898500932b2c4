<?xml version="1.0"?>
<package format="3">
  <name>lwr_meshes_description</name>
  <version>0.1.0</version>
  <description>The bundled KUKA LWR 4 with mesh collision geometry, written by core/examples/make_test_meshes.rs.</description>
  <maintainer email="dev@oxotica.invalid">oxotica</maintainer>
  <license>MIT</license>
</package>
