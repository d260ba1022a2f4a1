<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="in" from="a" to="b" priority="2" numLanes="2" width="3.5" speed="20.0"/>
    <edge id="ramp" from="r" to="b" priority="1" numLanes="1" width="3.5" speed="20.0" shape="100.000,-60.000 250.000,-24.000 330.000,-10.500 400.000,-7.000"/>
    <edge id="merge" from="b" to="c" priority="2" numLanes="3" width="3.5" speed="20.0"/>
    <edge id="out" from="c" to="d" priority="2" numLanes="2" width="3.5" speed="20.0"/>
</edges>
