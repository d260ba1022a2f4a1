<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="n0" x="0.000" y="0.000" type="priority"/>
    <node id="n1" x="200.000" y="0.000" type="priority"/>
    <node id="n2" x="200.000" y="120.000" type="priority"/>
    <node id="n3" x="0.000" y="120.000" type="priority"/>
</nodes>
