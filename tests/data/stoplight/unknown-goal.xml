<?xml version="1.0" encoding="UTF-8"?>
<stoplight-script format="1">
  <vehicle name="AUV 1" role="survey">
    <goal ref="Leg 1"/>
    <goal ref="Leg 9"/>
    <goal ref="Target"/>
    <goal ref="Leak"/>
    <goal ref="Search"/>
  </vehicle>
  <vehicle name="AUV 2" role="inspect"/>
</stoplight-script>
