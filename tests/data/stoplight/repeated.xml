<?xml version="1.0" encoding="UTF-8"?>
<stoplight-script format="1">
  <vehicle name="AUV 1" role="survey">
    <goal ref="Search"/>
    <goal ref="Photo"/>
  </vehicle>
  <vehicle name="AUV 2" role="inspect">
    <goal ref="Leg 3"/>
  </vehicle>
  <vehicle name="AUV 1" role="inspect"/>
</stoplight-script>
