<?xml version="1.0"?>
<package format="2">
  <name>drake_limit_walk_models</name>
  <version>0.1.0</version>
  <description>Drake model of the miniature humanoid "mighty", generated from RoKi's mighty.ztk.</description>
  <maintainer email="drake-limit-walk@example.invalid">drake_limit_walk</maintainer>
  <license>LGPL-3.0-or-later</license>
</package>
