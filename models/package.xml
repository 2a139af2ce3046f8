<?xml version="1.0"?>
<!-- Lets Drake's PackageMap resolve package://parsec_models/... to this directory. -->
<package format="2">
  <name>parsec_models</name>
  <version>0.1.0</version>
  <description>Sawyer arm and kitchen-table scene models for parsec-tui (primitive geometry).</description>
  <maintainer email="parsec-tui@example.org">parsec-tui</maintainer>
  <license>MIT</license>
</package>
