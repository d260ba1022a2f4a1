<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 03:05:46 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="3"/>
        <grid.length value="150"/>
    </grid_network>

    <output>
        <output-file value="grid3.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.set value="B1"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,300.00" origBoundary="0.00,0.00,300.00,300.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,160.40 -4.80,139.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,160.40 -1.60,139.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,160.40 -0.89,155.44"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.26" length="14.34" shape="-0.89,155.44 -0.85,155.15 1.40,151.40 5.15,149.15 10.40,148.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="10.40,154.80 7.95,155.15 6.20,156.20 5.15,157.95 4.80,160.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.26" length="19.35" shape="10.40,151.60 5.15,150.85 1.40,148.60 -0.85,144.85 -1.60,139.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.51" length="9.03" shape="4.80,139.60 5.15,142.05 6.20,143.80 7.95,144.85 10.40,145.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="20.80" shape="4.80,139.60 4.80,160.40"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="20.80" shape="1.60,139.60 1.60,160.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="8.96" length="18.06" shape="6.40,304.80 1.50,304.10 -2.00,302.00 -4.10,298.50 -4.80,293.60"/>
        <lane id=":A2_0_1" index="1" speed="7.66" length="12.90" shape="6.40,301.60 2.90,301.10 0.40,299.60 -1.10,297.10 -1.60,293.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="3.90" length="2.58" shape="4.80,293.60 4.90,294.30 5.20,294.80 5.70,295.10 6.40,295.20"/>
        <lane id=":A2_2_1" index="1" speed="6.08" length="7.74" shape="1.60,293.60 1.90,295.70 2.80,297.20 4.30,298.10 6.40,298.40"/>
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
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="145.20,160.40 144.85,157.95 143.80,156.20 142.05,155.15 139.60,154.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="145.20,160.40 145.20,139.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="148.40,160.40 148.40,139.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="148.40,160.40 149.11,155.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="149.11,155.44 149.15,155.15 151.40,151.40 155.15,149.15 160.40,148.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="160.40,154.80 157.95,155.15 156.20,156.20 155.15,157.95 154.80,160.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="160.40,154.80 139.60,154.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="160.40,151.60 139.60,151.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" shape="160.40,151.60 155.44,150.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="155.44,150.89 155.15,150.85 151.40,148.60 149.15,144.85 148.40,139.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="154.80,139.60 155.15,142.05 156.20,143.80 157.95,144.85 160.40,145.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="154.80,139.60 154.80,160.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="151.60,139.60 151.60,160.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="151.60,139.60 150.89,144.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" shape="150.89,144.56 150.85,144.85 148.60,148.60 144.85,150.85 139.60,151.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="139.60,145.20 142.05,144.85 143.80,143.80 144.85,142.05 145.20,139.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="139.60,145.20 160.40,145.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="139.60,148.40 160.40,148.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" shape="139.60,148.40 144.56,149.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" shape="144.56,149.11 144.85,149.15 148.60,151.40 150.85,155.15 151.60,160.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="13.89" length="20.80" shape="160.40,304.80 139.60,304.80"/>
        <lane id=":B2_0_1" index="1" speed="13.89" length="20.80" shape="160.40,301.60 139.60,301.60"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="9.26" length="5.01" shape="160.40,301.60 155.44,300.89"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.26" length="14.34" shape="155.44,300.89 155.15,300.85 151.40,298.60 149.15,294.85 148.40,289.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="154.80,289.60 155.15,292.05 156.20,293.80 157.95,294.85 160.40,295.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="9.26" length="19.35" shape="151.60,289.60 150.85,294.85 148.60,298.60 144.85,300.85 139.60,301.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="139.60,295.20 142.05,294.85 143.80,293.80 144.85,292.05 145.20,289.60"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="20.80" shape="139.60,295.20 160.40,295.20"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="20.80" shape="139.60,298.40 160.40,298.40"/>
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
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="295.20,160.40 294.85,157.95 293.80,156.20 292.05,155.15 289.60,154.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="295.20,160.40 295.20,139.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="298.40,160.40 298.40,139.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="20.80" shape="304.80,139.60 304.80,160.40"/>
        <lane id=":C1_3_1" index="1" speed="13.89" length="20.80" shape="301.60,139.60 301.60,160.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.26" length="5.01" shape="301.60,139.60 300.89,144.56"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="14.34" shape="300.89,144.56 300.85,144.85 298.60,148.60 294.85,150.85 289.60,151.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="289.60,145.20 292.05,144.85 293.80,143.80 294.85,142.05 295.20,139.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="19.35" shape="289.60,148.40 294.85,149.15 298.60,151.40 300.85,155.15 301.60,160.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="8.96" length="18.06" shape="304.80,293.60 304.10,298.50 302.00,302.00 298.50,304.10 293.60,304.80"/>
        <lane id=":C2_0_1" index="1" speed="7.66" length="12.90" shape="301.60,293.60 301.10,297.10 299.60,299.60 297.10,301.10 293.60,301.60"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="3.90" length="2.58" shape="293.60,295.20 294.30,295.10 294.80,294.80 295.10,294.30 295.20,293.60"/>
        <lane id=":C2_2_1" index="1" speed="6.08" length="7.74" shape="293.60,298.40 295.70,298.10 297.20,297.20 298.10,295.70 298.40,293.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="133.20" shape="4.80,6.40 4.80,139.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="133.20" shape="1.60,6.40 1.60,139.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="133.20" shape="6.40,-4.80 139.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="133.20" shape="6.40,-1.60 139.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="133.20" shape="-4.80,139.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="133.20" shape="-1.60,139.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="133.20" shape="4.80,160.40 4.80,293.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="133.20" shape="1.60,160.40 1.60,293.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="129.20" shape="10.40,145.20 139.60,145.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="129.20" shape="10.40,148.40 139.60,148.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="133.20" shape="-4.80,293.60 -4.80,160.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="133.20" shape="-1.60,293.60 -1.60,160.40"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="133.20" shape="6.40,295.20 139.60,295.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="133.20" shape="6.40,298.40 139.60,298.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="133.20" shape="139.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="133.20" shape="139.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="129.20" shape="154.80,10.40 154.80,139.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="129.20" shape="151.60,10.40 151.60,139.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="133.20" shape="160.40,-4.80 293.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="133.20" shape="160.40,-1.60 293.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="129.20" shape="139.60,154.80 10.40,154.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="129.20" shape="139.60,151.60 10.40,151.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="129.20" shape="145.20,139.60 145.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="129.20" shape="148.40,139.60 148.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="129.20" shape="154.80,160.40 154.80,289.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="129.20" shape="151.60,160.40 151.60,289.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="129.20" shape="160.40,145.20 289.60,145.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="129.20" shape="160.40,148.40 289.60,148.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="133.20" shape="139.60,304.80 6.40,304.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="133.20" shape="139.60,301.60 6.40,301.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="129.20" shape="145.20,289.60 145.20,160.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="129.20" shape="148.40,289.60 148.40,160.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="133.20" shape="160.40,295.20 293.60,295.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="133.20" shape="160.40,298.40 293.60,298.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="133.20" shape="293.60,4.80 160.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="133.20" shape="293.60,1.60 160.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="133.20" shape="304.80,6.40 304.80,139.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="133.20" shape="301.60,6.40 301.60,139.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="129.20" shape="289.60,154.80 160.40,154.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="129.20" shape="289.60,151.60 160.40,151.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="133.20" shape="295.20,139.60 295.20,6.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="133.20" shape="298.40,139.60 298.40,6.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="133.20" shape="304.80,160.40 304.80,293.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="133.20" shape="301.60,160.40 301.60,293.60"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="133.20" shape="293.60,304.80 160.40,304.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="133.20" shape="293.60,301.60 160.40,301.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="133.20" shape="295.20,293.60 295.20,160.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="133.20" shape="298.40,293.60 298.40,160.40"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="150.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_8_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1" shape="-6.40,160.40 6.40,160.40 6.84,158.18 7.40,157.40 8.18,156.84 9.18,156.51 10.40,156.40 10.40,143.60 8.18,143.16 7.40,142.60 6.84,141.82 6.51,140.82 6.40,139.60 -6.40,139.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="300.00" incLanes="B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_2_1" shape="6.40,306.40 6.40,293.60 -6.40,293.60 -6.04,297.51 -4.98,300.71 -3.20,303.20 -0.71,304.98 2.49,306.04">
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
    <junction id="B1" type="traffic_light" x="150.00" y="150.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="143.60,160.40 156.40,160.40 156.84,158.18 157.40,157.40 158.18,156.84 159.18,156.51 160.40,156.40 160.40,143.60 158.18,143.16 157.40,142.60 156.84,141.82 156.51,140.82 156.40,139.60 143.60,139.60 143.16,141.82 142.60,142.60 141.82,143.16 140.82,143.49 139.60,143.60 139.60,156.40 141.82,156.84 142.60,157.40 143.16,158.18 143.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="priority" x="150.00" y="300.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="160.40,306.40 160.40,293.60 158.18,293.16 157.40,292.60 156.84,291.82 156.51,290.82 156.40,289.60 143.60,289.60 143.16,291.82 142.60,292.60 141.82,293.16 140.82,293.49 139.60,293.60 139.60,306.40">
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
    <junction id="C1" type="priority" x="300.00" y="150.00" incLanes="C2C1_0 C2C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_8_0 :C1_6_0 :C1_7_0" shape="293.60,160.40 306.40,160.40 306.40,139.60 293.60,139.60 293.16,141.82 292.60,142.60 291.82,143.16 290.82,143.49 289.60,143.60 289.60,156.40 291.82,156.84 292.60,157.40 293.16,158.18 293.49,159.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="300.00" y="300.00" incLanes="C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_2_1" shape="306.40,293.60 293.60,293.60 293.60,306.40 297.51,306.04 300.71,304.98 303.20,303.20 304.98,300.71 306.04,297.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_8_0" type="internal" x="-0.89" y="155.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_6_0 :A1_6_1"/>
    <junction id=":B0_8_0" type="internal" x="144.56" y="-0.89" incLanes=":B0_7_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_3_1"/>
    <junction id=":B1_16_0" type="internal" x="149.11" y="155.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="155.44" y="150.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="150.89" y="144.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="144.56" y="149.11" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_8_0" type="internal" x="155.44" y="300.89" incLanes=":B2_2_0 A2B2_0 A2B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":C1_8_0" type="internal" x="300.89" y="144.56" incLanes=":C1_5_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_7_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_1" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_1" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_1" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_1" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>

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
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="1" toLane="1" dir="r" state="M"/>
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
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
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
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
