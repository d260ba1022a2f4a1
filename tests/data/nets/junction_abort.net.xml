<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 21:48:14 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tmp1.nod.xml"/>
        <edge-files value="tmp1.edg.xml"/>
    </input>

    <output>
        <output-file value="circuit1.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="true"/>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-60.00,0.00,260.00,120.00" origBoundary="-60.00,0.00,260.00,120.00" projParameter="!"/>

    <edge id="bottom" from="n0" to="n1" priority="-1" spreadType="center">
        <lane id="bottom_0" index="0" speed="20.00" length="200.00" width="3.50" shape="0.10,0.00 199.90,0.00"/>
    </edge>
    <edge id="east" from="n1" to="n2" priority="-1" spreadType="center" shape="200.00,0.00 205.23,0.23 210.42,0.91 215.53,2.04 220.52,3.62 225.36,5.62 230.00,8.04 234.41,10.85 238.57,14.04 242.43,17.57 245.96,21.43 249.15,25.59 251.96,30.00 254.38,34.64 256.38,39.48 257.96,44.47 259.09,49.58 259.77,54.77 260.00,60.00 259.77,65.23 259.09,70.42 257.96,75.53 256.38,80.52 254.38,85.36 251.96,90.00 249.15,94.42 245.96,98.57 242.43,102.43 238.57,105.96 234.41,109.15 230.00,111.96 225.36,114.38 220.52,116.38 215.53,117.96 210.42,119.09 205.23,119.77 200.00,120.00">
        <lane id="east_0" index="0" speed="20.00" length="188.44" width="3.50" shape="200.10,0.00 205.23,0.23 210.42,0.91 215.53,2.04 220.52,3.62 225.36,5.62 230.00,8.04 234.41,10.85 238.57,14.04 242.43,17.57 245.96,21.43 249.15,25.59 251.96,30.00 254.38,34.64 256.38,39.48 257.96,44.47 259.09,49.58 259.77,54.77 260.00,60.00 259.77,65.23 259.09,70.42 257.96,75.53 256.38,80.52 254.38,85.36 251.96,90.00 249.15,94.42 245.96,98.57 242.43,102.43 238.57,105.96 234.41,109.15 230.00,111.96 225.36,114.38 220.52,116.38 215.53,117.96 210.42,119.09 205.23,119.77 200.10,120.00"/>
    </edge>
    <edge id="top" from="n2" to="n3" priority="-1" spreadType="center">
        <lane id="top_0" index="0" speed="20.00" length="200.00" width="3.50" shape="199.90,120.00 0.10,120.00"/>
    </edge>
    <edge id="west" from="n3" to="n0" priority="-1" spreadType="center" shape="0.00,120.00 -5.23,119.77 -10.42,119.09 -15.53,117.96 -20.52,116.38 -25.36,114.38 -30.00,111.96 -34.41,109.15 -38.57,105.96 -42.43,102.43 -45.96,98.57 -49.15,94.42 -51.96,90.00 -54.38,85.36 -56.38,80.52 -57.96,75.53 -59.09,70.42 -59.77,65.23 -60.00,60.00 -59.77,54.77 -59.09,49.58 -57.96,44.47 -56.38,39.48 -54.38,34.64 -51.96,30.00 -49.15,25.59 -45.96,21.43 -42.43,17.57 -38.57,14.04 -34.41,10.85 -30.00,8.04 -25.36,5.62 -20.52,3.62 -15.53,2.04 -10.42,0.91 -5.23,0.23 0.00,0.00">
        <lane id="west_0" index="0" speed="20.00" length="188.44" width="3.50" shape="-0.10,120.00 -5.23,119.77 -10.42,119.09 -15.53,117.96 -20.52,116.38 -25.36,114.38 -30.00,111.96 -34.41,109.15 -38.57,105.96 -42.43,102.43 -45.96,98.57 -49.15,94.42 -51.96,90.00 -54.38,85.36 -56.38,80.52 -57.96,75.53 -59.09,70.42 -59.77,65.23 -60.00,60.00 -59.77,54.77 -59.09,49.58 -57.96,44.47 -56.38,39.48 -54.38,34.64 -51.96,30.00 -49.15,25.59 -45.96,21.43 -42.43,17.57 -38.57,14.04 -34.41,10.85 -30.00,8.04 -25.36,5.62 -20.52,3.62 -15.53,2.04 -10.42,0.91 -5.23,0.23 -0.10,0.00"/>
    </edge>

    <junction id="n0" type="priority" x="0.00" y="0.00" incLanes="west_0" intLanes="" shape="0.10,1.75 0.10,-1.75 -0.18,-1.74 -0.03,1.75">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="200.00" y="0.00" incLanes="bottom_0" intLanes="" shape="200.03,1.75 200.18,-1.74 199.90,-1.75 199.90,1.75">
        <request index="0" response="0" foes="0"/>
    </junction>
    )junction id="n2" type="priority" x="200.00" y="120.00" incLanes="east_0" intLanes="" shape="200.18,121.74 200.03,118.25 199.90,118.25 199.90,121.75">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n3" type="priority" x="0.00" y="120.00" incLanes="top_0" intLanes="" shape="0.10,121.75 0.10,118.25 -0.03,118.25 -0.18,121.74">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="east" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="west" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="west" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
