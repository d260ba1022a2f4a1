<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 14:29:00 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/open2.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/open2.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/open2.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="true"/>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="0"/>
        <junctions.limit-turn-speed value="-1"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,688.91,285.36" origBoundary="0.00,0.00,688.91,285.36" projParameter="!"/>

    <edge id="curve" from="b" to="c" priority="-1" spreadType="center" shape="300.00,0.00 313.08,0.34 326.13,1.37 339.11,3.08 351.98,5.46 364.70,8.52 377.25,12.24 389.59,16.61 401.68,21.61 413.50,27.25 425.00,33.49 436.16,40.33 446.95,47.75 457.33,55.71 467.28,64.21 476.78,73.22">
        <lane id="curve_0" index="0" speed="20.00" length="196.33" width="3.50" shape="300.18,-1.75 313.18,-1.41 326.31,-0.37 339.38,1.35 352.34,3.75 365.16,6.83 377.79,10.57 390.22,14.97 402.40,20.01 414.29,25.69 425.88,31.98 437.11,38.86 447.98,46.33 458.43,54.35 468.45,62.91 477.89,71.86"/>
        <lane id="curve_1" index="1" speed="20.00" length="196.33" width="3.50" shape="300.09,1.75 312.99,2.09 325.95,3.11 338.84,4.81 351.61,7.18 364.25,10.21 376.71,13.90 388.96,18.24 400.97,23.21 412.70,28.81 424.12,35.01 435.21,41.80 445.92,49.16 456.23,57.07 466.11,65.51 475.48,74.40"/>
    </edge>
    <edge id="in" from="a" to="b" priority="-1" spreadType="center">
        <lane id="in_0" index="0" speed="20.00" length="300.00" width="3.50" shape="0.00,-1.75 299.87,-1.75"/>
        <lane id="in_1" index="1" speed="20.00" length="300.00" width="3.50" shape="0.00,1.75 299.87,1.75"/>
    </edge>
    <edge id="out" from="c" to="d" priority="-1" spreadType="center">
        <lane id="out_0" index="0" speed="20.00" length="300.00" width="3.50" shape="478.11,72.08 690.15,284.12"/>
        <lane id="out_1" index="1" speed="20.00" length="300.00" width="3.50" shape="475.63,74.55 687.67,286.59"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,3.50 0.00,-3.50"/>
    <junction id="b" type="priority" x="300.00" y="0.00" incLanes="in_0 in_1" intLanes="" shape="300.04,3.50 300.22,-3.50 299.87,-3.50 299.87,3.50">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="c" type="priority" x="476.78" y="73.22" incLanes="curve_0 curve_1" intLanes="" shape="474.40,75.79 479.35,70.84 479.09,70.59 474.27,75.67">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="d" type="dead_end" x="688.91" y="285.36" incLanes="out_0 out_1" intLanes="" shape="691.38,282.88 686.43,287.83"/>

    <connection from="curve" to="out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="curve" to="out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="in" to="curve" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="in" to="curve" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
