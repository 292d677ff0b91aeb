<?xml version="1.0" encoding="UTF-8"?>
<!-- The straight layout: a 300 m two-lane, two-way road; one pedestrian crossing at x = 88.5 m. -->
<nodes>
    <node id="W" x="0.0" y="0.0" type="dead_end"/>
    <node id="X" x="88.5" y="0.0" type="priority"/>
    <node id="E" x="300.0" y="0.0" type="dead_end"/>
</nodes>
