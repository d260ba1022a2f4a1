<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 21:40:32 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/circuit3.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/circuit3.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/circuit3.net.xml"/>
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
        <lane id="bottom_0" index="0" speed="20.00" length="200.00" width="3.50" shape="0.21,-3.50 199.79,-3.50"/>
        <lane id="bottom_1" index="1" speed="20.00" length="200.00" width="3.50" shape="0.21,0.00 199.79,0.00"/>
        <lane id="bottom_2" index="2" speed="20.00" length="200.00" width="3.50" shape="0.21,3.50 199.79,3.50"/>
    </edge>
    <edge id="east" from="n1" to="n2" priority="-1" spreadType="center" shape="200.00,0.00 205.23,0.23 210.42,0.91 215.53,2.04 220.52,3.62 225.36,5.62 230.00,8.04 234.41,10.85 238.57,14.04 242.43,17.57 245.96,21.43 249.15,25.59 251.96,30.00 254.38,34.64 256.38,39.48 257.96,44.47 259.09,49.58 259.77,54.77 260.00,60.00 259.77,65.23 259.09,70.42 257.96,75.53 256.38,80.52 254.38,85.36 251.96,90.00 249.15,94.42 245.96,98.57 242.43,102.43 238.57,105.96 234.41,109.15 230.00,111.96 225.36,114.38 220.52,116.38 215.53,117.96 210.42,119.09 205.23,119.77 200.00,120.00">
        <lane id="east_0" index="0" speed="20.00" length="188.44" width="3.50" shape="200.37,-3.49 205.53,-3.26 211.03,-2.54 216.44,-1.34 221.72,0.33 226.84,2.45 231.75,5.00 236.42,7.98 240.82,11.35 244.90,15.10 248.65,19.18 252.02,23.58 255.00,28.25 257.55,33.16 259.67,38.28 261.34,43.56 262.54,48.97 263.26,54.47 263.50,60.00 263.26,65.53 262.54,71.03 261.34,76.44 259.67,81.72 257.55,86.84 255.00,91.75 252.02,96.42 248.65,100.82 244.90,104.90 240.82,108.65 236.42,112.02 231.75,115.00 226.84,117.55 221.72,119.67 216.44,121.34 211.03,122.54 205.53,123.26 200.37,123.49"/>
        <lane id="east_1" index="1" speed="20.00" length="188.44" width="3.50" shape="200.21,0.01 205.23,0.23 210.42,0.91 215.53,2.04 220.52,3.62 225.36,5.62 230.00,8.04 234.41,10.85 238.57,14.04 242.43,17.57 245.96,21.43 249.15,25.59 251.96,30.00 254.38,34.64 256.38,39.48 257.96,44.47 259.09,49.58 259.77,54.77 260.00,60.00 259.77,65.23 259.09,70.42 257.96,75.53 256.38,80.52 254.38,85.36 251.96,90.00 249.15,94.42 245.96,98.57 242.43,102.43 238.57,105.96 234.41,109.15 230.00,111.96 225.36,114.38 220.52,116.38 215.53,117.96 210.42,119.09 205.23,119.77 200.21,119.99"/>
        <lane id="east_2" index="2" speed="20.00" length="188.44" width="3.50" shape="200.06,3.51 204.92,3.72 209.81,4.36 214.62,5.43 219.32,6.91 223.88,8.80 228.25,11.07 232.41,13.72 236.31,16.72 239.95,20.05 243.28,23.69 246.28,27.59 248.93,31.75 251.20,36.12 253.09,40.68 254.57,45.38 255.64,50.19 256.28,55.08 256.50,60.00 256.28,64.92 255.64,69.81 254.57,74.62 253.09,79.32 251.20,83.88 248.93,88.25 246.28,92.41 243.28,96.31 239.95,99.95 236.31,103.28 232.41,106.28 228.25,108.93 223.88,111.20 219.32,113.09 214.62,114.57 209.81,115.64 204.92,116.28 200.06,116.49"/>
    </edge>
    <edge id="top" from="n2" to="n3" priority="-1" spreadType="center">
        <lane id="top_0" index="0" speed="20.00" length="200.00" width="3.50" shape="199.79,123.50 0.21,123.50"/>
        <lane id="top_1" index="1" speed="20.00" length="200.00" width="3.50" shape="199.79,120.00 0.21,120.00"/>
        <lane id="top_2" index="2" speed="20.00" length="200.00" width="3.50" shape="199.79,116.50 0.21,116.50"/>
    </edge>
    <edge id="west" from="n3" to="n0" priority="-1" spreadType="center" shape="0.00,120.00 -5.23,119.77 -10.42,119.09 -15.53,117.96 -20.52,116.38 -25.36,114.38 -30.00,111.96 -34.41,109.15 -38.57,105.96 -42.43,102.43 -45.96,98.57 -49.15,94.42 -51.96,90.00 -54.38,85.36 -56.38,80.52 -57.96,75.53 -59.09,70.42 -59.77,65.23 -60.00,60.00 -59.77,54.77 -59.09,49.58 -57.96,44.47 -56.38,39.48 -54.38,34.64 -51.96,30.00 -49.15,25.59 -45.96,21.43 -42.43,17.57 -38.57,14.04 -34.41,10.85 -30.00,8.04 -25.36,5.62 -20.52,3.62 -15.53,2.04 -10.42,0.91 -5.23,0.23 0.00,0.00">
        <lane id="west_0" index="0" speed="20.00" length="188.44" width="3.50" shape="-0.37,123.49 -5.53,123.26 -11.03,122.54 -16.44,121.34 -21.72,119.67 -26.84,117.55 -31.75,115.00 -36.42,112.02 -40.82,108.65 -44.90,104.90 -48.65,100.82 -52.02,96.42 -55.00,91.75 -57.55,86.84 -59.67,81.72 -61.34,76.44 -62.54,71.03 -63.26,65.53 -63.50,60.00 -63.26,54.47 -62.54,48.97 -61.34,43.56 -59.67,38.28 -57.55,33.16 -55.00,28.25 -52.02,23.58 -48.65,19.18 -44.90,15.10 -40.82,11.35 -36.42,7.98 -31.75,5.00 -26.84,2.45 -21.72,0.33 -16.44,-1.34 -11.03,-2.54 -5.53,-3.26 -0.37,-3.49"/>
        <lane id="west_1" index="1" speed="20.00" length="188.44" width="3.50" shape="-0.21,119.99 -5.23,119.77 -10.42,119.09 -15.53,117.96 -20.52,116.38 -25.36,114.38 -30.00,111.96 -34.41,109.15 -38.57,105.96 -42.43,102.43 -45.96,98.57 -49.15,94.42 -51.96,90.00 -54.38,85.36 -56.38,80.52 -57.96,75.53 -59.09,70.42 -59.77,65.23 -60.00,60.00 -59.77,54.77 -59.09,49.58 -57.96,44.47 -56.38,39.48 -54.38,34.64 -51.96,30.00 -49.15,25.59 -45.96,21.43 -42.43,17.57 -38.57,14.04 -34.41,10.85 -30.00,8.04 -25.36,5.62 -20.52,3.62 -15.53,2.04 -10.42,0.91 -5.23,0.23 -0.21,0.01"/>
        <lane id="west_2" index="2" speed="20.00" length="188.44" width="3.50" shape="-0.06,116.49 -4.92,116.28 -9.81,115.64 -14.62,114.57 -19.32,113.09 -23.88,111.20 -28.25,108.93 -32.41,106.28 -36.31,103.28 -39.95,99.95 -43.28,96.31 -46.28,92.41 -48.93,88.25 -51.20,83.88 -53.09,79.32 -54.57,74.62 -55.64,69.81 -56.28,64.92 -56.50,60.00 -56.28,55.08 -55.64,50.19 -54.57,45.38 -53.09,40.68 -51.20,36.12 -48.93,31.75 -46.28,27.59 -43.28,23.69 -39.95,20.05 -36.31,16.72 -32.41,13.72 -28.25,11.07 -23.88,8.80 -19.32,6.91 -14.62,5.43 -9.81,4.36 -4.92,3.72 -0.06,3.51"/>
    </edge>

    <junction id="n0" type="priority" x="0.00" y="0.00" incLanes="west_0 west_1 west_2" intLanes="" shape="0.21,5.25 0.21,-5.25 -0.44,-5.24 0.01,5.25">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>
    <junction id="n1" type="priority" x="200.00" y="0.00" incLanes="bottom_0 bottom_1 bottom_2" intLanes="" shape="199.99,5.25 200.44,-5.24 199.79,-5.25 199.79,5.25">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>
    <junction id="n2" type="priority" x="200.00" y="120.00" incLanes="east_0 east_1 east_2" intLanes="" shape="200.44,125.24 199.99,114.75 199.79,114.75 199.79,125.25">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>
    <junction id="n3" type="priority" x="0.00" y="120.00" incLanes="top_0 top_1 top_2" intLanes="" shape="0.21,125.25 0.21,114.75 0.01,114.75 -0.44,125.24">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>

    <connection from="bottom" to="east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom" to="east" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="bottom" to="east" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from="east" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="east" to="top" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="east" to="top" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from="top" to="west" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="west" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="top" to="west" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from="west" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="west" to="bottom" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="west" to="bottom" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
