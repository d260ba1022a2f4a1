<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-lane motorway with an on-ramp: the ramp's lane becomes an acceleration lane of 250 m on the right
     of the main lanes, which ends. -->
<nodes>
    <node id="a" x="0.000" y="0.000" type="priority"/>
    <node id="r" x="100.000" y="-60.000" type="priority"/>
    <node id="b" x="400.000" y="0.000" type="priority"/>
    <node id="c" x="650.000" y="0.000" type="priority"/>
    <node id="d" x="1300.000" y="0.000" type="priority"/>
</nodes>
