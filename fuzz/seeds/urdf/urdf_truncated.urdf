<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="upper"><collision><geometry><box size="0.1 0.1 0.4"/></geometry></collision></link>
  <link name="tip"/>
  <joint name