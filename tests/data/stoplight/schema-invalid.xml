<?xml version="1.0" encoding="UTF-8"?>
<stoplight-script format="1">
  <vehicle name="AUV 1" role="pilot">
    <goal ref="Leg 1"/>
    <wait seconds="10"/>
  </vehicle>
  <vehicle role="inspect"/>
</stoplight-script>
