<?xml version="1.0" encoding="UTF-8"?>
<!-- The tjunction layout: a main road from the west ends at J in a north-south cross road.
     X carries the main road's crossing (70 m ahead of the ego in 02 and 05); C the cross road's
     crossing 17 m north of J (scenario 09). -->
<nodes>
    <node id="W" x="0.0" y="0.0" type="dead_end"/>
    <node id="X" x="102.5" y="0.0" type="priority"/>
    <node id="J" x="200.0" y="0.0" type="priority"/>
    <node id="C" x="200.0" y="17.0" type="priority"/>
    <node id="N" x="200.0" y="120.0" type="dead_end"/>
    <node id="S" x="200.0" y="-120.0" type="dead_end"/>
</nodes>
