<?xml version="1.0" encoding="UTF-8"?>
<!-- Routes of the straight layout. The session inserts the actors of each scene on these routes and
     then places and moves them (benchmark.md section 3); persons are inserted on their sidewalk edge. -->
<routes>
    <route id="ego_straight" edges="WX XE"/>
    <route id="parked_east" edges="WX XE"/>
    <route id="parked_west" edges="EX XW"/>
    <route id="oncoming_straight" edges="EX XW"/>
</routes>
