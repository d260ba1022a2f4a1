<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 17:05:18 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/merge.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/merge.edg.xml"/>
        <connection-files value="/work/main/sumo_nets/merge.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/merge.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-60.00,1300.00,0.00" origBoundary="0.00,-60.00,1300.00,0.00" projParameter="!"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="20.00" length="3.00" width="3.50" shape="398.47,-8.83 401.47,-8.75"/>
    </edge>
    <edge id=":b_1" function="internal">
        <lane id=":b_1_0" index="0" speed="20.00" length="3.00" width="3.50" shape="398.47,-5.25 401.47,-5.25"/>
        <lane id=":b_1_1" index="1" speed="20.00" length="3.00" width="3.50" shape="398.47,-1.75 401.47,-1.75"/>
    </edge>
    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="20.00" length="8.00" width="3.50" shape="646.00,-5.25 654.00,-5.25"/>
        <lane id=":c_0_1" index="1" speed="20.00" length="8.00" width="3.50" shape="646.00,-1.75 654.00,-1.75"/>
    </edge>

    <edge id="in" from="a" to="b" priority="2">
        <lane id="in_0" index="0" speed="20.00" length="398.47" width="3.50" shape="0.00,-5.25 398.47,-5.25"/>
        <lane id="in_1" index="1" speed="20.00" length="398.47" width="3.50" shape="0.00,-1.75 398.47,-1.75"/>
    </edge>
    <edge id="merge" from="b" to="c" priority="2">
        <lane id="merge_0" index="0" speed="20.00" length="244.53" width="3.50" shape="401.47,-8.75 646.00,-8.75"/>
        <lane id="merge_1" index="1" speed="20.00" length="244.53" width="3.50" shape="401.47,-5.25 646.00,-5.25"/>
        <lane id="merge_2" index="2" speed="20.00" length="244.53" width="3.50" shape="401.47,-1.75 646.00,-1.75"/>
    </edge>
    <edge id="out" from="c" to="d" priority="2">
        <lane id="out_0" index="0" speed="20.00" length="646.00" width="3.50" shape="654.00,-5.25 1300.00,-5.25"/>
        <lane id="out_1" index="1" speed="20.00" length="646.00" width="3.50" shape="654.00,-1.75 1300.00,-1.75"/>
    </edge>
    <edge id="ramp" from="r" to="b" priority="1" shape="100.00,-60.00 250.00,-24.00 330.00,-10.50 400.00,-7.00">
        <lane id="ramp_0" index="0" speed="20.00" length="303.53" width="3.50" shape="100.41,-61.70 250.35,-25.72 330.19,-12.24 398.47,-8.83"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="b" type="priority" x="400.00" y="0.00" incLanes="ramp_0 in_0 in_1" intLanes=":b_0_0 :b_1_0 :b_1_1" shape="401.47,0.00 401.47,-10.50 398.47,-10.58 398.47,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="c" type="priority" x="650.00" y="0.00" incLanes="merge_0 merge_1 merge_2" intLanes=":c_0_0 :c_0_1" shape="654.00,0.00 654.00,-7.00 650.96,-7.91 649.04,-9.59 647.81,-10.24 646.00,-10.50 646.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="d" type="dead_end" x="1300.00" y="0.00" incLanes="out_0 out_1" intLanes="" shape="1300.00,-7.00 1300.00,0.00"/>
    <junction id="r" type="dead_end" x="100.00" y="-60.00" incLanes="" intLanes="" shape="100.00,-60.00 100.82,-63.40"/>

    <connection from="in" to="merge" fromLane="0" toLane="1" via=":b_1_0" dir="s" state="M"/>
    <connection from="in" to="merge" fromLane="1" toLane="2" via=":b_1_1" dir="s" state="M"/>
    <connection from="merge" to="out" fromLane="1" toLane="0" via=":c_0_0" dir="s" state="M"/>
    <connection from="merge" to="out" fromLane="2" toLane="1" via=":c_0_1" dir="s" state="M"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0" via=":b_0_0" dir="s" state="M"/>

    <connection from=":b_0" to="merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_1" to="merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b_1" to="merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c_0" to="out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_0" to="out" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
