<?xml version="1.0" encoding="UTF-8"?>
<!-- Ids are non-negative: a goal's and a vehicle's. -->
<plan name="Negative" format="1">
  <fleet>
    <vehicle name="A" id="-1" speed="2"/>
  </fleet>
  <goal name="Mission" id="-5">
    <operation><surface/></operation>
  </goal>
</plan>
