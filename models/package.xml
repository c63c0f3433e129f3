<?xml version="1.0"?>
<package format="2">
  <name>c4drake</name>
  <version>0.1.0</version>
  <description>Models of the c4drake scene: Baxter, the Connect Four board, chips, table and feeder.</description>
  <maintainer email="c4drake@example.invalid">c4drake</maintainer>
  <license>MIT</license>
</package>
