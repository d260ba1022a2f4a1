<?xml version="1.0" encoding="UTF-8"?>
<!-- SUMO's lane 0 is a sidewalk, lane 1 a bus lane, lanes 2 and 3 are for everyone: the ego's road has two
     lanes. Built with: netconvert -n street.nod.xml -e street.edg.xml -o street.net.xml
     (no-internal-links, offset.disable-normalization, output.street-names false). -->
<edges>
    <edge id="street" from="w" to="e" numLanes="4" width="3.5" speed="14.0">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="bus"/>
    </edge>
</edges>
