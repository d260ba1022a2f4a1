<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23 17:45:30 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="speed_zone.nod.xml"/>
        <edge-files value="speed_zone.edg.xml"/>
    </input>

    <output>
        <output-file value="speed_zone.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,0.00" origBoundary="0.00,0.00,700.00,0.00" projParameter="!"/>

    <edge id=":zone_in_0" function="internal">
        <lane id=":zone_in_0_0" index="0" speed="14.16" length="0.10" width="3.50" shape="250.00,-5.25 250.00,-5.25"/>
        <lane id=":zone_in_0_1" index="1" speed="14.16" length="0.10" width="3.50" shape="250.00,-1.75 250.00,-1.75"/>
    </edge>
    <edge id=":zone_out_0" function="internal">
        <lane id=":zone_out_0_0" index="0" speed="14.16" length="0.10" width="3.50" shape="450.00,-5.25 450.00,-5.25"/>
        <lane id=":zone_out_0_1" index="1" speed="14.16" length="0.10" width="3.50" shape="450.00,-1.75 450.00,-1.75"/>
    </edge>

    <edge id="after" from="zone_out" to="e" priority="-1">
        <lane id="after_0" index="0" speed="20.00" length="250.00" width="3.50" shape="450.00,-5.25 700.00,-5.25"/>
        <lane id="after_1" index="1" speed="20.00" length="250.00" width="3.50" shape="450.00,-1.75 700.00,-1.75"/>
    </edge>
    <edge id="before" from="w" to="zone_in" priority="-1">
        <lane id="before_0" index="0" speed="20.00" length="250.00" width="3.50" shape="0.00,-5.25 250.00,-5.25"/>
        <lane id="before_1" index="1" speed="20.00" length="250.00" width="3.50" shape="0.00,-1.75 250.00,-1.75"/>
    </edge>
    <edge id="zone" from="zone_in" to="zone_out" priority="-1">
        <lane id="zone_0" index="0" speed="8.33" length="200.00" width="3.50" shape="250.00,-5.25 450.00,-5.25"/>
        <lane id="zone_1" index="1" speed="8.33" length="200.00" width="3.50" shape="250.00,-1.75 450.00,-1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="700.00" y="0.00" incLanes="after_0 after_1" intLanes="" shape="700.00,-7.00 700.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="zone_in" type="priority" x="250.00" y="0.00" incLanes="before_0 before_1" intLanes=":zone_in_0_0 :zone_in_0_1" shape="250.00,0.00 250.00,-7.00 250.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="zone_out" type="priority" x="450.00" y="0.00" incLanes="zone_0 zone_1" intLanes=":zone_out_0_0 :zone_out_0_1" shape="450.00,0.00 450.00,-7.00 450.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="before" to="zone" fromLane="0" toLane="0" via=":zone_in_0_0" dir="s" state="M"/>
    <connection from="before" to="zone" fromLane="1" toLane="1" via=":zone_in_0_1" dir="s" state="M"/>
    <connection from="zone" to="after" fromLane="0" toLane="0" via=":zone_out_0_0" dir="s" state="M"/>
    <connection from="zone" to="after" fromLane="1" toLane="1" via=":zone_out_0_1" dir="s" state="M"/>

    <connection from=":zone_in_0" to="zone" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":zone_in_0" to="zone" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":zone_out_0" to="after" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":zone_out_0" to="after" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
