<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 21:40:32 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/circuit2.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/circuit2.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/circuit2.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-60.00,0.00,260.00,120.00" origBoundary="-60.00,0.00,260.00,120.00" projParameter="!"/>

    <edge id="bottom" from="n0" to="n1" priority="-1" spreadType="center">
        <lane id="bottom_0" index="0" speed="20.00" length="200.00" width="3.50" shape="0.13,-1.75 199.87,-1.75"/>
        <lane id="bottom_1" index="1" speed="20.00" length="200.00" width="3.50" shape="0.13,1.75 199.87,1.75"/>
    </edge>
    <edge id="east" from="n1" to="n2" priority="-1" spreadType="center" shape="200.00,0.00 205.23,0.23 210.42,0.91 215.53,2.04 220.52,3.62 225.36,5.62 230.00,8.04 234.41,10.85 238.57,14.04 242.43,17.57 245.96,21.43 249.15,25.59 251.96,30.00 254.38,34.64 256.38,39.48 257.96,44.47 259.09,49.58 259.77,54.77 260.00,60.00 259.77,65.23 259.09,70.42 257.96,75.53 256.38,80.52 254.38,85.36 251.96,90.00 249.15,94.42 245.96,98.57 242.43,102.43 238.57,105.96 234.41,109.15 230.00,111.96 225.36,114.38 220.52,116.38 215.53,117.96 210.42,119.09 205.23,119.77 200.00,120.00">
        <lane id="east_0" index="0" speed="20.00" length="188.44" width="3.50" shape="200.20,-1.74 205.38,nan 210.72,-0.81 215.98,0.35 221.12,1.97 226.10,4.03 230.88,6.52 235.42,9.42 239.69,12.70 243.66,16.34 247.30,20.31 250.58,24.58 253.48,29.12 255.97,33.90 258.03,38.88 259.65,44.02 260.81,49.28 261.52,54.62 261.75,60.00 261.52,65.38 260.81,70.72 259.65,75.98 258.03,81.12 255.97,86.10 253.48,90.88 250.58,95.42 247.30,99.69 243.66,103.66 239.69,107.30 235.42,110.58 230.88,113.48 226.10,115.97 221.12,118.03 215.98,119.65 210.72,120.81 205.38,121.52 200.20,121.74"/>
        <lane id="east_1" index="1" speed="20.00" length="188.44" width="3.50" shape="200.05,1.75 205.08,1.97 210.11,2.64 215.08,3.74 219.92,5.26 224.62,7.21 229.12,9.56 233.41,12.29 237.44,15.38 241.19,18.81 244.62,22.56 247.71,26.59 250.44,30.88 252.79,35.38 254.74,40.08 256.26,44.92 257.36,49.89 258.03,54.92 258.25,60.00 258.03,65.08 257.36,70.11 256.26,75.08 254.74,79.92 252.79,84.62 250.44,89.12 247.71,93.41 244.62,97.44 241.19,101.19 237.44,104.62 233.41,107.71 229.12,110.44 224.62,112.79 219.92,114.74 215.08,116.26 210.11,117.36 205.08,118.03 200.05,118.25"/>
    </edge>
    <edge id="top" from="n2" to="n3" priority="-1" spreadType="center">
        <lane id="top_0" index="0" speed="20.00" length="200.00" width="3.50" shape="199.87,121.75 0.13,121.75"/>
        <lane id="top_1" index="1" speed="20.00" length="200.00" width="3.50" shape="199.87,118.25 0.13,118.25"/>
    </edge>
    <edge id="west" from="n3" to="n0" priority="-1" spreadType="center" shape="0.00,120.00 -5.23,119.77 -10.42,119.09 -15.53,117.96 -20.52,116.38 -25.36,114.38 -30.00,111.96 -34.41,109.15 -38.57,105.96 -42.43,102.43 -45.96,98.57 -49.15,94.42 -51.96,90.00 -54.38,85.36 -56.38,80.52 -57.96,75.53 -59.09,70.42 -59.77,65.23 -60.00,60.00 -59.77,54.77 -59.09,49.58 -57.96,44.47 -56.38,39.48 -54.38,34.64 -51.96,30.00 -49.15,25.59 -45.96,21.43 -42.43,17.57 -38.57,14.04 -34.41,10.85 -30.00,8.04 -25.36,5.62 -20.52,3.62 -15.53,2.04 -10.42,0.91 -5.23,0.23 0.00,0.00">
        <lane id="west_0" index="0" speed="20.00" length="188.44" width="3.50" shape="-0.20,121.74 -5.38,121.52 -10.72,120.81 -15.98,119.65 -21.12,118.03 -26.10,115.97 -30.88,113.48 -35.42,110.58 -39.69,107.30 -43.66,103.66 -47.30,99.69 -50.58,95.42 -53.48,90.88 -55.97,86.10 -58.03,81.12 -59.65,75.98 -60.81,70.72 -61.52,65.38 -61.75,60.00 -61.52,54.62 -60.81,49.28 -59.65,44.02 -58.03,38.88 -55.97,33.90 -53.48,29.12 -50.58,24.58 -47.30,20.31 -43.66,16.34 -39.69,12.70 -35.42,9.42 -30.88,6.52 -26.10,4.03 -21.12,1.97 -15.98,0.35 -10.72,-0.81 -5.38,-1.52 -0.20,-1.74"/>
        <lane id="west_1" index="1" speed="20.00" length="188.44" width="3.50" shape="-0.05,118.25 -5.08,118.03 -10.11,117.36 -15.08,116.26 -19.92,114.74 -24.62,112.79 -29.12,110.44 -33.41,107.71 -37.44,104.62 -41.19,101.19 -44.62,97.44 -47.71,93.41 -50.44,89.12 -52.79,84.62 -54.74,79.92 -56.26,75.08 -57.36,70.11 -58.03,65.08 -58.25,60.00 -58.03,54.92 -57.36,49.89 -56.26,44.92 -54.74,40.08 -52.79,35.38 -50.44,30.88 -47.71,26.59 -44.62,22.56 -41.19,18.81 -37.44,15.38 -33.41,12.29 -29.12,9.56 -24.62,7.21 -19.92,5.26 -15.08,3.74 -10.11,2.64 -5.08,1.97 -0.05,1.75"/>
    </edge>

    <junction id="n0" type="priority" x="0.00" y="0.00" incLanes="west_0 west_1" intLanes="" shape="0.13,3.50 0.13,-3.50 -0.28,-3.49 0.03,3.50">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n1" type="priority" x="200.00" y="0.00" incLanes="bottom_0 bottom_1" intLanes="" shape="199.97,3.50 200.28,-3.49 199.87,-3.50 199.87,3.50">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n2" type="priority" x="200.00" y="120.00" incLanes="east_0 east_1" intLanes="" shape="200.28,123.49 199.97,116.50 199.87,116.50 199.87,123.50">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n3" type="priority" x="0.00" y="120.00" incLanes="top_0 top_1" intLanes="" shape="0.13,123.50 0.13,116.50 0.03,116.50 -0.28,123.49">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>

    <connection from="bottom" to="east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom" to="east" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="east" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="east" to="top" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="top" to="west" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="west" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="west" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="west" to="bottom" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
