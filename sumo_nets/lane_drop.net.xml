<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 17:05:18 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/lane_drop.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/lane_drop.edg.xml"/>
        <connection-files value="/work/main/sumo_nets/lane_drop.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/lane_drop.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1200.00,0.00" origBoundary="0.00,0.00,1200.00,0.00" projParameter="!"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="20.00" length="8.00" width="3.50" shape="596.00,-5.25 604.00,-5.25"/>
        <lane id=":b_0_1" index="1" speed="20.00" length="8.00" width="3.50" shape="596.00,-1.75 604.00,-1.75"/>
    </edge>

    <edge id="three" from="a" to="b" priority="-1">
        <lane id="three_0" index="0" speed="20.00" length="596.00" width="3.50" shape="0.00,-8.75 596.00,-8.75"/>
        <lane id="three_1" index="1" speed="20.00" length="596.00" width="3.50" shape="0.00,-5.25 596.00,-5.25"/>
        <lane id="three_2" index="2" speed="20.00" length="596.00" width="3.50" shape="0.00,-1.75 596.00,-1.75"/>
    </edge>
    <edge id="two" from="b" to="c" priority="-1">
        <lane id="two_0" index="0" speed="20.00" length="596.00" width="3.50" shape="604.00,-5.25 1200.00,-5.25"/>
        <lane id="two_1" index="1" speed="20.00" length="596.00" width="3.50" shape="604.00,-1.75 1200.00,-1.75"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>
    <junction id="b" type="priority" x="600.00" y="0.00" incLanes="three_0 three_1 three_2" intLanes=":b_0_0 :b_0_1" shape="604.00,0.00 604.00,-7.00 600.96,-7.91 599.04,-9.59 597.81,-10.24 596.00,-10.50 596.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="c" type="dead_end" x="1200.00" y="0.00" incLanes="two_0 two_1" intLanes="" shape="1200.00,-7.00 1200.00,0.00"/>

    <connection from="three" to="two" fromLane="1" toLane="0" via=":b_0_0" dir="s" state="M"/>
    <connection from="three" to="two" fromLane="2" toLane="1" via=":b_0_1" dir="s" state="M"/>

    <connection from=":b_0" to="two" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_0" to="two" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
