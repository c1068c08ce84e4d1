<?xml version="1.0" encoding="UTF-8"?>
<!-- Never read: the args name a file that does not exist. -->
<stoplight-script format="1">
  <vehicle name="AUV 1" role="survey">
    <goal ref="Leg 1"/>
    <goal ref="Leg 2"/>
    <goal ref="Leg 3"/>
    <goal ref="Leg 4"/>
    <goal ref="Leg 5"/>
    <goal ref="Leg 6"/>
    <goal ref="Leg 7"/>
  </vehicle>
  <vehicle name="AUV 2" role="inspect"/>
</stoplight-script>
