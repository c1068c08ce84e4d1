<?xml version="1.0" encoding="UTF-8"?>
<stoplight-script format="1">
  <vehicle name="AUV 1" role="survey">
    <goal ref="Leg 1"/>
    <goal ref="Leg 2"/>
    <goal ref="Leg 3"/>
    <goal ref="Leg 4"/>
    <goal ref="Leg 5"/>
    <goal ref="Leg 6 start"/>
    <goal ref="Photo"/>
  </vehicle>
  <vehicle name="AUV 2" role="inspect"/>
  <vehicle name="REMUS" role="survey">
    <goal ref="Leg 6 end"/>
    <goal ref="Leg 7"/>
    <goal ref="Leg 8"/>
  </vehicle>
</stoplight-script>
