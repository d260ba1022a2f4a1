<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="in" to="merge" fromLane="0" toLane="1"/>
    <connection from="in" to="merge" fromLane="1" toLane="2"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0"/>
    <connection from="merge" to="out" fromLane="1" toLane="0"/>
    <connection from="merge" to="out" fromLane="2" toLane="1"/>
</connections>
