<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 07:29:22 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.x-number value="3"/>
        <grid.y-number value="5"/>
        <grid.x-length value="150"/>
        <grid.y-length value="30"/>
    </grid_network>

    <output>
        <output-file value="cross_short.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,120.00" origBoundary="0.00,0.00,300.00,120.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,40.40 -4.80,19.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,40.40 -1.60,19.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,40.40 -0.89,35.44"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.26" length="14.34" shape="-0.89,35.44 -0.85,35.15 1.40,31.40 5.15,29.15 10.40,28.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="10.40,34.80 7.95,35.15 6.20,36.20 5.15,37.95 4.80,40.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.26" length="19.35" shape="10.40,31.60 5.15,30.85 1.40,28.60 -0.85,24.85 -1.60,19.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.51" length="9.03" shape="4.80,19.60 5.15,22.05 6.20,23.80 7.95,24.85 10.40,25.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="20.80" shape="4.80,19.60 4.80,40.40"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="20.80" shape="1.60,19.60 1.60,40.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,70.40 -4.80,49.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,70.40 -1.60,49.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,70.40 -0.89,65.44"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="9.26" length="14.34" shape="-0.89,65.44 -0.85,65.15 1.40,61.40 5.15,59.15 10.40,58.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="10.40,64.80 7.95,65.15 6.20,66.20 5.15,67.95 4.80,70.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="9.26" length="19.35" shape="10.40,61.60 5.15,60.85 1.40,58.60 -0.85,54.85 -1.60,49.60"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="6.51" length="9.03" shape="4.80,49.60 5.15,52.05 6.20,53.80 7.95,54.85 10.40,55.20"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="13.89" length="20.80" shape="4.80,49.60 4.80,70.40"/>
        <lane id=":A2_6_1" index="1" speed="13.89" length="20.80" shape="1.60,49.60 1.60,70.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,100.40 -4.80,79.60"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,100.40 -1.60,79.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,100.40 -0.89,95.44"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="9.26" length="14.34" shape="-0.89,95.44 -0.85,95.15 1.40,91.40 5.15,89.15 10.40,88.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="10.40,94.80 7.95,95.15 6.20,96.20 5.15,97.95 4.80,100.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="9.26" length="19.35" shape="10.40,91.60 5.15,90.85 1.40,88.60 -0.85,84.85 -1.60,79.60"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="6.51" length="9.03" shape="4.80,79.60 5.15,82.05 6.20,83.80 7.95,84.85 10.40,85.20"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="13.89" length="20.80" shape="4.80,79.60 4.80,100.40"/>
        <lane id=":A3_6_1" index="1" speed="13.89" length="20.80" shape="1.60,79.60 1.60,100.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="8.96" length="18.06" shape="6.40,124.80 1.50,124.10 -2.00,122.00 -4.10,118.50 -4.80,113.60"/>
        <lane id=":A4_0_1" index="1" speed="7.66" length="12.90" shape="6.40,121.60 2.90,121.10 0.40,119.60 -1.10,117.10 -1.60,113.60"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="3.90" length="2.58" shape="4.80,113.60 4.90,114.30 5.20,114.80 5.70,115.10 6.40,115.20"/>
        <lane id=":A4_2_1" index="1" speed="6.08" length="7.74" shape="1.60,113.60 1.90,115.70 2.80,117.20 4.30,118.10 6.40,118.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="145.20,10.40 144.85,7.95 143.80,6.20 142.05,5.15 139.60,4.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.26" length="19.35" shape="148.40,10.40 149.15,5.15 151.40,1.40 155.15,-0.85 160.40,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.51" length="9.03" shape="160.40,4.80 157.95,5.15 156.20,6.20 155.15,7.95 154.80,10.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="20.80" shape="160.40,4.80 139.60,4.80"/>
        <lane id=":B0_3_1" index="1" speed="13.89" length="20.80" shape="160.40,1.60 139.60,1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" shape="139.60,-4.80 160.40,-4.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" shape="139.60,-1.60 160.40,-1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.26" length="5.01" shape="139.60,-1.60 144.56,-0.89"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.26" length="14.34" shape="144.56,-0.89 144.85,-0.85 148.60,1.40 150.85,5.15 151.60,10.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="145.20,40.40 144.85,37.95 143.80,36.20 142.05,35.15 139.60,34.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="145.20,40.40 145.20,19.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="148.40,40.40 148.40,19.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="148.40,40.40 149.11,35.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="149.11,35.44 149.15,35.15 151.40,31.40 155.15,29.15 160.40,28.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="160.40,34.80 157.95,35.15 156.20,36.20 155.15,37.95 154.80,40.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="160.40,34.80 139.60,34.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="160.40,31.60 139.60,31.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="19.35" shape="160.40,31.60 155.15,30.85 151.40,28.60 149.15,24.85 148.40,19.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="154.80,19.60 155.15,22.05 156.20,23.80 157.95,24.85 160.40,25.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="154.80,19.60 154.80,40.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="151.60,19.60 151.60,40.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="151.60,19.60 150.89,24.56"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="150.89,24.56 150.85,24.85 148.60,28.60 144.85,30.85 139.60,31.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="139.60,25.20 142.05,24.85 143.80,23.80 144.85,22.05 145.20,19.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="139.60,25.20 160.40,25.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="139.60,28.40 160.40,28.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="19.35" shape="139.60,28.40 144.85,29.15 148.60,31.40 150.85,35.15 151.60,40.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="145.20,70.40 144.85,67.95 143.80,66.20 142.05,65.15 139.60,64.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="145.20,70.40 145.20,49.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="148.40,70.40 148.40,49.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="148.40,70.40 149.11,65.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="149.11,65.44 149.15,65.15 151.40,61.40 155.15,59.15 160.40,58.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="160.40,64.80 157.95,65.15 156.20,66.20 155.15,67.95 154.80,70.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="160.40,64.80 139.60,64.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="160.40,61.60 139.60,61.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="19.35" shape="160.40,61.60 155.15,60.85 151.40,58.60 149.15,54.85 148.40,49.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="154.80,49.60 155.15,52.05 156.20,53.80 157.95,54.85 160.40,55.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="154.80,49.60 154.80,70.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="151.60,49.60 151.60,70.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="151.60,49.60 150.89,54.56"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="150.89,54.56 150.85,54.85 148.60,58.60 144.85,60.85 139.60,61.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="139.60,55.20 142.05,54.85 143.80,53.80 144.85,52.05 145.20,49.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="139.60,55.20 160.40,55.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="139.60,58.40 160.40,58.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="19.35" shape="139.60,58.40 144.85,59.15 148.60,61.40 150.85,65.15 151.60,70.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="145.20,100.40 144.85,97.95 143.80,96.20 142.05,95.15 139.60,94.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" shape="145.20,100.40 145.20,79.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" shape="148.40,100.40 148.40,79.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" shape="148.40,100.40 149.11,95.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" shape="149.11,95.44 149.15,95.15 151.40,91.40 155.15,89.15 160.40,88.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="160.40,94.80 157.95,95.15 156.20,96.20 155.15,97.95 154.80,100.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" shape="160.40,94.80 139.60,94.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" shape="160.40,91.60 139.60,91.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="19.35" shape="160.40,91.60 155.15,90.85 151.40,88.60 149.15,84.85 148.40,79.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" shape="154.80,79.60 155.15,82.05 156.20,83.80 157.95,84.85 160.40,85.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" shape="154.80,79.60 154.80,100.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" shape="151.60,79.60 151.60,100.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" shape="151.60,79.60 150.89,84.56"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" shape="150.89,84.56 150.85,84.85 148.60,88.60 144.85,90.85 139.60,91.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" shape="139.60,85.20 142.05,84.85 143.80,83.80 144.85,82.05 145.20,79.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" shape="139.60,85.20 160.40,85.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" shape="139.60,88.40 160.40,88.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="19.35" shape="139.60,88.40 144.85,89.15 148.60,91.40 150.85,95.15 151.60,100.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="13.89" length="20.80" shape="160.40,124.80 139.60,124.80"/>
        <lane id=":B4_0_1" index="1" speed="13.89" length="20.80" shape="160.40,121.60 139.60,121.60"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="9.26" length="5.01" shape="160.40,121.60 155.44,120.89"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="9.26" length="14.34" shape="155.44,120.89 155.15,120.85 151.40,118.60 149.15,114.85 148.40,109.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.51" length="9.03" shape="154.80,109.60 155.15,112.05 156.20,113.80 157.95,114.85 160.40,115.20"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="9.26" length="19.35" shape="151.60,109.60 150.85,114.85 148.60,118.60 144.85,120.85 139.60,121.60"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="6.51" length="9.03" shape="139.60,115.20 142.05,114.85 143.80,113.80 144.85,112.05 145.20,109.60"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="13.89" length="20.80" shape="139.60,115.20 160.40,115.20"/>
        <lane id=":B4_6_1" index="1" speed="13.89" length="20.80" shape="139.60,118.40 160.40,118.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="3.90" length="2.58" shape="295.20,6.40 295.10,5.70 294.80,5.20 294.30,4.90 293.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="6.08" length="7.74" shape="298.40,6.40 298.10,4.30 297.20,2.80 295.70,1.90 293.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.96" length="18.06" shape="293.60,-4.80 298.50,-4.10 302.00,-2.00 304.10,1.50 304.80,6.40"/>
        <lane id=":C0_2_1" index="1" speed="7.66" length="12.90" shape="293.60,-1.60 297.10,-1.10 299.60,0.40 301.10,2.90 301.60,6.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="295.20,40.40 294.85,37.95 293.80,36.20 292.05,35.15 289.60,34.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="295.20,40.40 295.20,19.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="298.40,40.40 298.40,19.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="20.80" shape="304.80,19.60 304.80,40.40"/>
        <lane id=":C1_3_1" index="1" speed="13.89" length="20.80" shape="301.60,19.60 301.60,40.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.26" length="5.01" shape="301.60,19.60 300.89,24.56"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="14.34" shape="300.89,24.56 300.85,24.85 298.60,28.60 294.85,30.85 289.60,31.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="289.60,25.20 292.05,24.85 293.80,23.80 294.85,22.05 295.20,19.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="19.35" shape="289.60,28.40 294.85,29.15 298.60,31.40 300.85,35.15 301.60,40.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="295.20,70.40 294.85,67.95 293.80,66.20 292.05,65.15 289.60,64.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="295.20,70.40 295.20,49.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="298.40,70.40 298.40,49.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="13.89" length="20.80" shape="304.80,49.60 304.80,70.40"/>
        <lane id=":C2_3_1" index="1" speed="13.89" length="20.80" shape="301.60,49.60 301.60,70.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="9.26" length="5.01" shape="301.60,49.60 300.89,54.56"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.26" length="14.34" shape="300.89,54.56 300.85,54.85 298.60,58.60 294.85,60.85 289.60,61.60"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="289.60,55.20 292.05,54.85 293.80,53.80 294.85,52.05 295.20,49.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="19.35" shape="289.60,58.40 294.85,59.15 298.60,61.40 300.85,65.15 301.60,70.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="295.20,100.40 294.85,97.95 293.80,96.20 292.05,95.15 289.60,94.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" shape="295.20,100.40 295.20,79.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" shape="298.40,100.40 298.40,79.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="13.89" length="20.80" shape="304.80,79.60 304.80,100.40"/>
        <lane id=":C3_3_1" index="1" speed="13.89" length="20.80" shape="301.60,79.60 301.60,100.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="9.26" length="5.01" shape="301.60,79.60 300.89,84.56"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="9.26" length="14.34" shape="300.89,84.56 300.85,84.85 298.60,88.60 294.85,90.85 289.60,91.60"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="289.60,85.20 292.05,84.85 293.80,83.80 294.85,82.05 295.20,79.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="19.35" shape="289.60,88.40 294.85,89.15 298.60,91.40 300.85,95.15 301.60,100.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="8.96" length="18.06" shape="304.80,113.60 304.10,118.50 302.00,122.00 298.50,124.10 293.60,124.80"/>
        <lane id=":C4_0_1" index="1" speed="7.66" length="12.90" shape="301.60,113.60 301.10,117.10 299.60,119.60 297.10,121.10 293.60,121.60"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="3.90" length="2.58" shape="293.60,115.20 294.30,115.10 294.80,114.80 295.10,114.30 295.20,113.60"/>
        <lane id=":C4_2_1" index="1" speed="6.08" length="7.74" shape="293.60,118.40 295.70,118.10 297.20,117.20 298.10,115.70 298.40,113.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="13.20" shape="4.80,6.40 4.80,19.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="13.20" shape="1.60,6.40 1.60,19.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="133.20" shape="6.40,-4.80 139.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="133.20" shape="6.40,-1.60 139.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="13.20" shape="-4.80,19.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="13.20" shape="-1.60,19.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="9.20" shape="4.80,40.40 4.80,49.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="9.20" shape="1.60,40.40 1.60,49.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="129.20" shape="10.40,25.20 139.60,25.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="129.20" shape="10.40,28.40 139.60,28.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="9.20" shape="-4.80,49.60 -4.80,40.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="9.20" shape="-1.60,49.60 -1.60,40.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="9.20" shape="4.80,70.40 4.80,79.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="9.20" shape="1.60,70.40 1.60,79.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="129.20" shape="10.40,55.20 139.60,55.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="129.20" shape="10.40,58.40 139.60,58.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="9.20" shape="-4.80,79.60 -4.80,70.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="9.20" shape="-1.60,79.60 -1.60,70.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="13.20" shape="4.80,100.40 4.80,113.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="13.20" shape="1.60,100.40 1.60,113.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="129.20" shape="10.40,85.20 139.60,85.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="129.20" shape="10.40,88.40 139.60,88.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="13.20" shape="-4.80,113.60 -4.80,100.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="13.20" shape="-1.60,113.60 -1.60,100.40"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="133.20" shape="6.40,115.20 139.60,115.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="133.20" shape="6.40,118.40 139.60,118.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="133.20" shape="139.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="133.20" shape="139.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="9.20" shape="154.80,10.40 154.80,19.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="9.20" shape="151.60,10.40 151.60,19.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="133.20" shape="160.40,-4.80 293.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="133.20" shape="160.40,-1.60 293.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="129.20" shape="139.60,34.80 10.40,34.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="129.20" shape="139.60,31.60 10.40,31.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="9.20" shape="145.20,19.60 145.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="9.20" shape="148.40,19.60 148.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="9.20" shape="154.80,40.40 154.80,49.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="9.20" shape="151.60,40.40 151.60,49.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="129.20" shape="160.40,25.20 289.60,25.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="129.20" shape="160.40,28.40 289.60,28.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="129.20" shape="139.60,64.80 10.40,64.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="129.20" shape="139.60,61.60 10.40,61.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="9.20" shape="145.20,49.60 145.20,40.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="9.20" shape="148.40,49.60 148.40,40.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="9.20" shape="154.80,70.40 154.80,79.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="9.20" shape="151.60,70.40 151.60,79.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="129.20" shape="160.40,55.20 289.60,55.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="129.20" shape="160.40,58.40 289.60,58.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="129.20" shape="139.60,94.80 10.40,94.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="129.20" shape="139.60,91.60 10.40,91.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="9.20" shape="145.20,79.60 145.20,70.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="9.20" shape="148.40,79.60 148.40,70.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="9.20" shape="154.80,100.40 154.80,109.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="9.20" shape="151.60,100.40 151.60,109.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="129.20" shape="160.40,85.20 289.60,85.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="129.20" shape="160.40,88.40 289.60,88.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="133.20" shape="139.60,124.80 6.40,124.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="133.20" shape="139.60,121.60 6.40,121.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="9.20" shape="145.20,109.60 145.20,100.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="9.20" shape="148.40,109.60 148.40,100.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="133.20" shape="160.40,115.20 293.60,115.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="133.20" shape="160.40,118.40 293.60,118.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="133.20" shape="293.60,4.80 160.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="133.20" shape="293.60,1.60 160.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="13.20" shape="304.80,6.40 304.80,19.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="13.20" shape="301.60,6.40 301.60,19.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="129.20" shape="289.60,34.80 160.40,34.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="129.20" shape="289.60,31.60 160.40,31.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="13.20" shape="295.20,19.60 295.20,6.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="13.20" shape="298.40,19.60 298.40,6.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="9.20" shape="304.80,40.40 304.80,49.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="9.20" shape="301.60,40.40 301.60,49.60"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="129.20" shape="289.60,64.80 160.40,64.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="129.20" shape="289.60,61.60 160.40,61.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="9.20" shape="295.20,49.60 295.20,40.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="9.20" shape="298.40,49.60 298.40,40.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="9.20" shape="304.80,70.40 304.80,79.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="9.20" shape="301.60,70.40 301.60,79.60"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="129.20" shape="289.60,94.80 160.40,94.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="129.20" shape="289.60,91.60 160.40,91.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="9.20" shape="295.20,79.60 295.20,70.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="9.20" shape="298.40,79.60 298.40,70.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="13.20" shape="304.80,100.40 304.80,113.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="13.20" shape="301.60,100.40 301.60,113.60"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="133.20" shape="293.60,124.80 160.40,124.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="133.20" shape="293.60,121.60 160.40,121.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="13.20" shape="295.20,113.60 295.20,100.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="13.20" shape="298.40,113.60 298.40,100.40"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="30.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_8_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1" shape="-6.40,40.40 6.40,40.40 6.84,38.18 7.40,37.40 8.18,36.84 9.18,36.51 10.40,36.40 10.40,23.60 8.18,23.16 7.40,22.60 6.84,21.82 6.51,20.82 6.40,19.60 -6.40,19.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="60.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_8_0 :A2_3_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_6_1" shape="-6.40,70.40 6.40,70.40 6.84,68.18 7.40,67.40 8.18,66.84 9.18,66.51 10.40,66.40 10.40,53.60 8.18,53.16 7.40,52.60 6.84,51.82 6.51,50.82 6.40,49.60 -6.40,49.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="90.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_8_0 :A3_3_0 :A3_4_0 :A3_5_0 :A3_6_0 :A3_6_1" shape="-6.40,100.40 6.40,100.40 6.84,98.18 7.40,97.40 8.18,96.84 9.18,96.51 10.40,96.40 10.40,83.60 8.18,83.16 7.40,82.60 6.84,81.82 6.51,80.82 6.40,79.60 -6.40,79.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="0.00" y="120.00" incLanes="B4A4_0 B4A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_2_0 :A4_2_1" shape="6.40,126.40 6.40,113.60 -6.40,113.60 -6.04,117.51 -4.98,120.71 -3.20,123.20 -0.71,124.98 2.49,126.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="150.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_3_1 :B0_5_0 :B0_5_1 :B0_8_0" shape="143.60,10.40 156.40,10.40 156.84,8.18 157.40,7.40 158.18,6.84 159.18,6.51 160.40,6.40 160.40,-6.40 139.60,-6.40 139.60,6.40 141.82,6.84 142.60,7.40 143.16,8.18 143.49,9.18">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="150.00" y="30.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_17_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_15_0" shape="143.60,40.40 156.40,40.40 156.84,38.18 157.40,37.40 158.18,36.84 159.18,36.51 160.40,36.40 160.40,23.60 158.18,23.16 157.40,22.60 156.84,21.82 156.51,20.82 156.40,19.60 143.60,19.60 143.16,21.82 142.60,22.60 141.82,23.16 140.82,23.49 139.60,23.60 139.60,36.40 141.82,36.84 142.60,37.40 143.16,38.18 143.49,39.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="150.00" y="60.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_17_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_15_0" shape="143.60,70.40 156.40,70.40 156.84,68.18 157.40,67.40 158.18,66.84 159.18,66.51 160.40,66.40 160.40,53.60 158.18,53.16 157.40,52.60 156.84,51.82 156.51,50.82 156.40,49.60 143.60,49.60 143.16,51.82 142.60,52.60 141.82,53.16 140.82,53.49 139.60,53.60 139.60,66.40 141.82,66.84 142.60,67.40 143.16,68.18 143.49,69.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="150.00" y="90.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_17_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_15_0" shape="143.60,100.40 156.40,100.40 156.84,98.18 157.40,97.40 158.18,96.84 159.18,96.51 160.40,96.40 160.40,83.60 158.18,83.16 157.40,82.60 156.84,81.82 156.51,80.82 156.40,79.60 143.60,79.60 143.16,81.82 142.60,82.60 141.82,83.16 140.82,83.49 139.60,83.60 139.60,96.40 141.82,96.84 142.60,97.40 143.16,98.18 143.49,99.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="150.00" y="120.00" incLanes="C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_8_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1" shape="160.40,126.40 160.40,113.60 158.18,113.16 157.40,112.60 156.84,111.82 156.51,110.82 156.40,109.60 143.60,109.60 143.16,111.82 142.60,112.60 141.82,113.16 140.82,113.49 139.60,113.60 139.60,126.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="300.00" y="0.00" incLanes="C1C0_0 C1C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_2_1" shape="293.60,6.40 306.40,6.40 306.04,2.49 304.98,-0.71 303.20,-3.20 300.71,-4.98 297.51,-6.04 293.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="300.00" y="30.00" incLanes="C2C1_0 C2C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_8_0 :C1_6_0 :C1_7_0" shape="293.60,40.40 306.40,40.40 306.40,19.60 293.60,19.60 293.16,21.82 292.60,22.60 291.82,23.16 290.82,23.49 289.60,23.60 289.60,36.40 291.82,36.84 292.60,37.40 293.16,38.18 293.49,39.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="300.00" y="60.00" incLanes="C3C2_0 C3C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_3_0 :C2_3_1 :C2_8_0 :C2_6_0 :C2_7_0" shape="293.60,70.40 306.40,70.40 306.40,49.60 293.60,49.60 293.16,51.82 292.60,52.60 291.82,53.16 290.82,53.49 289.60,53.60 289.60,66.40 291.82,66.84 292.60,67.40 293.16,68.18 293.49,69.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="300.00" y="90.00" incLanes="C4C3_0 C4C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_3_0 :C3_3_1 :C3_8_0 :C3_6_0 :C3_7_0" shape="293.60,100.40 306.40,100.40 306.40,79.60 293.60,79.60 293.16,81.82 292.60,82.60 291.82,83.16 290.82,83.49 289.60,83.60 289.60,96.40 291.82,96.84 292.60,97.40 293.16,98.18 293.49,99.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="300.00" y="120.00" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_0_1 :C4_2_0 :C4_2_1" shape="306.40,113.60 293.60,113.60 293.60,126.40 297.51,126.04 300.71,124.98 303.20,123.20 304.98,120.71 306.04,117.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_8_0" type="internal" x="-0.89" y="35.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_6_0 :A1_6_1"/>
    <junction id=":A2_8_0" type="internal" x="-0.89" y="65.44" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_4_0 :A2_6_0 :A2_6_1"/>
    <junction id=":A3_8_0" type="internal" x="-0.89" y="95.44" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_4_0 :A3_6_0 :A3_6_1"/>
    <junction id=":B0_8_0" type="internal" x="144.56" y="-0.89" incLanes=":B0_7_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_3_1"/>
    <junction id=":B1_16_0" type="internal" x="149.11" y="35.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="150.89" y="24.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B2_16_0" type="internal" x="149.11" y="65.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="150.89" y="54.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B3_16_0" type="internal" x="149.11" y="95.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="150.89" y="84.56" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B4_8_0" type="internal" x="155.44" y="120.89" incLanes=":B4_2_0 A4B4_0 A4B4_1" intLanes=":B4_4_0 :B4_6_0 :B4_6_1"/>
    <junction id=":C1_8_0" type="internal" x="300.89" y="24.56" incLanes=":C1_5_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_7_0"/>
    <junction id=":C2_8_0" type="internal" x="300.89" y="54.56" incLanes=":C2_5_0 C3C2_0 C3C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_7_0"/>
    <junction id=":C3_8_0" type="internal" x="300.89" y="84.56" incLanes=":C3_5_0 C4C3_0 C4C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_7_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_5_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_6_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_6_1" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_5_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_6_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_6_1" dir="s" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" dir="l" state="m"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_2_0" dir="r" state="M"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_1" dir="r" state="M"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" dir="s" state="m"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="s" state="M"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" dir="s" state="M"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" dir="l" state="m"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="r" state="M"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" dir="s" state="M"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_6_1" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_1" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_4_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_4_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_4_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_7_0" dir="l" state="m"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" dir="l" state="M"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" dir="l" state="M"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="s" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" dir="s" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_2_0" dir="r" state="M"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_2_1" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_3_1" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_3_1" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" dir="l" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_0_1" dir="l" state="M"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" dir="s" state="M"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_0_1" dir="s" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_2_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_8_0" dir="l" state="m"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_5" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_6" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_6" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_8_0" dir="l" state="m"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_5" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_6" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_6" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="l" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" via=":C2_8_0" dir="l" state="m"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" via=":C3_8_0" dir="l" state="m"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C4_2" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_2" to="C4C3" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
