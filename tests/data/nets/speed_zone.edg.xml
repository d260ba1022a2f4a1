<?xml version="1.0" encoding="UTF-8"?>
<!-- Two lanes; the middle edge is a 30 km/h zone. Built with:
     netconvert -n speed_zone.nod.xml -e speed_zone.edg.xml -o speed_zone.net.xml
     (offset.disable-normalization, output.street-names false). -->
<edges>
    <edge id="before" from="w" to="zone_in" numLanes="2" width="3.5" speed="20.0"/>
    <edge id="zone" from="zone_in" to="zone_out" numLanes="2" width="3.5" speed="8.33"/>
    <edge id="after" from="zone_out" to="e" numLanes="2" width="3.5" speed="20.0"/>
</edges>
