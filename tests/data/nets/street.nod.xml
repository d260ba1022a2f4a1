<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight urban street of 500 m. -->
<nodes>
    <node id="w" x="0.000" y="0.000" type="priority"/>
    <node id="e" x="500.000" y="0.000" type="priority"/>
</nodes>
