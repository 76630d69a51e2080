<?xml version="1.0"?>
<robot name="bad">
<link name="base"></link><joint name="j1" type="revolute"><parent link="base"/><child link="nowhere"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>
