<?xml version="1.0" encoding="UTF-8"?>
<!-- Names and values that DOT and HTML-like labels must escape. -->
<plan name="Quotes &quot;q&quot;, back\slash, &lt;tags&gt; &amp; more" format="1">
  <definitions><coordinate name="a&quot;b" x="1" y="2" z="3"/></definitions>
  <world><variable name="x&lt;y" type="number" source="s&amp;t"/></world>
  <goal name="Root &lt;B&gt;bold&lt;/B&gt;">
    <goal name="say &quot;hi&quot; \N \G \L">
      <constraint><var name="x&lt;y" op="lt" value="3"/></constraint>
      <operation><waypoint><request><coordinate ref="a&quot;b"/></request></waypoint></operation>
    </goal>
    <goal name="&amp;amp; ]]&gt; &lt;!-- --&gt; {&quot;}" id="40">
      <dependency ref="say &quot;hi&quot; \N \G \L"/>
      <operation><action type="do&lt;it&gt;"><param name="p&quot;" value="v\"/></action></operation>
    </goal>
  </goal>
</plan>
