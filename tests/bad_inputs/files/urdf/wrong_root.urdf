<?xml version="1.0"?>
<model name="x"><link name="a"/></model>
