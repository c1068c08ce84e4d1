<?xml version="1.0"?>
<!-- A tab, by character reference, in a goal name: lint refuses what
     compile could not encode. -->
<plan name="p" format="1">
  <goal name="a&#9;b"/>
</plan>
