<?xml version="1.0" encoding="UTF-8"?>
<!-- A whole script for tests/data/stoplight/plan.xml with three vehicles:
     what the print-script option prints is the script that runs. -->
<stoplight-script format="1">
  <vehicle name="REMUS" role="survey">
    <goal ref="Leg 1"/>
    <goal ref="Leg 2"/>
    <stoplight/>
    <goal ref="Leg 6"/>
    <goal ref="Leg 7"/>
    <goal ref="Leg 8"/>
  </vehicle>
  <vehicle name="AUV 1" role="both">
    <goal ref="Leg 3"/>
    <goal ref="Leg 4"/>
    <goal ref="Leg 5"/>
    <stoplight/>
    <goal ref="Photo"/>
  </vehicle>
  <vehicle name="AUV 2" role="inspect"/>
</stoplight-script>
