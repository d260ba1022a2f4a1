<?xml version="1.0" encoding="UTF-8"?>
<!-- An open two-lane road: 300 m straight, a 45-degree left curve of 250 m radius, 300 m straight. -->
<nodes>
    <node id="a" x="0.000" y="0.000" type="priority"/>
    <node id="b" x="300.000" y="0.000" type="priority"/>
    <node id="c" x="476.777" y="73.223" type="priority"/>
    <node id="d" x="688.909" y="285.355" type="priority"/>
</nodes>
