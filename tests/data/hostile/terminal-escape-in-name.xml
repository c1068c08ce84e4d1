<?xml version="1.0"?>
<!-- XML 1.0 lets a plan carry C1 controls (CSI here) by character
     reference: none may reach the terminal raw, in any message. -->
<plan name="p" format="1">
  <goal name="root">
    <goal name="x&#x9B;31m"/>
    <goal name="x&#x9B;31m"/>
  </goal>
</plan>
