<?xml version="1.0"?>
<package format="3">
  <name>ff_hand</name>
  <version>0.1.0</version>
  <description>A four-finger test hand: two phalanges per finger, box meshes (metres).</description>
  <license>MIT OR Apache-2.0</license>
</package>
