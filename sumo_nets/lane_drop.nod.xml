<?xml version="1.0" encoding="UTF-8"?>
<!-- A motorway whose right lane ends: 3 lanes for 600 m, then 2 lanes for 600 m. -->
<nodes>
    <node id="a" x="0.000" y="0.000" type="priority"/>
    <node id="b" x="600.000" y="0.000" type="priority"/>
    <node id="c" x="1200.000" y="0.000" type="priority"/>
</nodes>
