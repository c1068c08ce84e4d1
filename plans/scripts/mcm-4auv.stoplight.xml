<?xml version="1.0" encoding="UTF-8"?>
<!--
  A stoplight script for plans/mcm-4auv.xml with all four vehicles, as the
  user of a script-based system would plan it in advance
  (docs/stoplight.md). Run it with the stoplight system of `biimaps sim`
  or `biimaps sweep` and their script option.

  The two REMUS mow half the box each and check in with everybody at a
  stoplight halfway; the two Nessies, which carry the cameras, take the
  targets as they come. The print-script option of
  `biimaps sim` prints the default rule's script to start from.
-->
<stoplight-script format="1">
  <vehicle name="REMUS 1" role="survey">
    <goal ref="Leg 1"/>
    <goal ref="Leg 2"/>
    <goal ref="Leg 3"/>
    <stoplight/>
    <goal ref="Leg 4"/>
    <goal ref="Leg 5"/>
    <goal ref="Leg 6"/>
  </vehicle>
  <vehicle name="Nessie 1" role="inspect"/>
  <vehicle name="REMUS 2" role="survey">
    <goal ref="Leg 7"/>
    <goal ref="Leg 8"/>
    <goal ref="Leg 9"/>
    <stoplight/>
    <goal ref="Leg 10"/>
    <goal ref="Leg 11"/>
    <goal ref="Leg 12"/>
  </vehicle>
  <vehicle name="Nessie 2" role="inspect"/>
</stoplight-script>
