<?xml version="1.0" encoding="UTF-8"?>
<!-- The right lane leads nowhere: its vehicles must change left before it ends. -->
<connections>
    <connection from="three" to="two" fromLane="1" toLane="0"/>
    <connection from="three" to="two" fromLane="2" toLane="1"/>
</connections>
