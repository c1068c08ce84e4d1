<?xml version="1.0" encoding="UTF-8"?>
<stoplight-script format="1">
  <vehicle name="AUV 1" role="survey">
    <goal ref="Search"/>
  </vehicle>
  <vehicle name="AUV 2" role="survey"/>
  <vehicle name="REMUS" role="inspect">
    <goal ref="Photo"/>
  </vehicle>
</stoplight-script>
