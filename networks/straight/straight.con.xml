<?xml version="1.0" encoding="UTF-8"?>
<!-- Unprioritised crossing (vehicles keep right of way) covering the fixed crossing points 67 m and 70 m ahead of the ego start (x = 87 and 90). -->
<connections>
    <crossing node="X" edges="WX XW" priority="false" width="4.0"/>
</connections>
