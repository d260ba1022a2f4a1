<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight road of 700 m: 250 m at 72 km/h, 200 m at 30 km/h, 250 m at 72 km/h. -->
<nodes>
    <node id="w" x="0.000" y="0.000" type="priority"/>
    <node id="zone_in" x="250.000" y="0.000" type="priority"/>
    <node id="zone_out" x="450.000" y="0.000" type="priority"/>
    <node id="e" x="700.000" y="0.000" type="priority"/>
</nodes>
