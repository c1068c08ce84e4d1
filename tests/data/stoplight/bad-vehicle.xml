<?xml version="1.0" encoding="UTF-8"?>
<stoplight-script format="1">
  <vehicle name="AUV 1" role="survey">
    <goal ref="Search"/>
    <goal ref="Photo"/>
  </vehicle>
  <vehicle name="REMUS" role="survey"/>
  <vehicle name="AUV 9" role="inspect"/>
</stoplight-script>
