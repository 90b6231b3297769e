<?xml version="1.0"?>
<machine name="r"><link name="a"/></machine>
