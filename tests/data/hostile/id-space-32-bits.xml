<?xml version="1.0"?>
<!-- The largest 32-bit id: status frames count the id space in 32 bits,
     so the front end refuses it as sim would. -->
<plan name="p" format="1" id-bits="32">
  <goal name="g" id="4294967295"/>
</plan>
