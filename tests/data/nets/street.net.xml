<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 17:28:43 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="street.nod.xml"/>
        <edge-files value="street.edg.xml"/>
    </input>

    <output>
        <output-file value="street.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,500.00,0.00" origBoundary="0.00,0.00,500.00,0.00" projParameter="!"/>

    <edge id="street" from="w" to="e" priority="-1">
        <lane id="street_0" index="0" allow="pedestrian" speed="14.00" length="500.00" width="2.00" shape="0.00,-11.50 500.00,-11.50"/>
        <lane id="street_1" index="1" allow="bus" speed="14.00" length="500.00" width="3.50" shape="0.00,-8.75 500.00,-8.75"/>
        <lane id="street_2" index="2" speed="14.00" length="500.00" width="3.50" shape="0.00,-5.25 500.00,-5.25"/>
        <lane id="street_3" index="3" speed="14.00" length="500.00" width="3.50" shape="0.00,-1.75 500.00,-1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="500.00" y="0.00" incLanes="street_0 street_1 street_2 street_3" intLanes="" shape="500.00,-12.50 500.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-12.50"/>

</net>
