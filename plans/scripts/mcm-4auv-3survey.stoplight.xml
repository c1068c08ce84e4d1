<?xml version="1.0" encoding="UTF-8"?>
<!-- A user's stoplight script for plans/mcm-4auv.xml with 4 vehicles:
     three survey (legs in proportion to speed: 5, 4 and 3), one inspects.
     The default rule gives two inspectors (docs/stoplight.md); this is the
     alternative docs/experiment.md compares it with. -->
<stoplight-script format="1">
  <vehicle name="REMUS 1" role="survey">
    <goal ref="Leg 1"/>
    <goal ref="Leg 2"/>
    <goal ref="Leg 3"/>
    <goal ref="Leg 4"/>
    <goal ref="Leg 5"/>
  </vehicle>
  <vehicle name="Nessie 1" role="inspect"/>
  <vehicle name="REMUS 2" role="survey">
    <goal ref="Leg 6"/>
    <goal ref="Leg 7"/>
    <goal ref="Leg 8"/>
    <goal ref="Leg 9"/>
  </vehicle>
  <vehicle name="Nessie 2" role="survey">
    <goal ref="Leg 10"/>
    <goal ref="Leg 11"/>
    <goal ref="Leg 12"/>
  </vehicle>
</stoplight-script>
