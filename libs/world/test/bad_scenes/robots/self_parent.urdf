<robot name="self_parent">
  <link name="base"/>
  <link name="a"/>
  <joint name="base_a" type="fixed"><parent link="base"/><child link="a"/></joint>
  <joint name="a_a" type="fixed"><parent link="a"/><child link="a"/></joint>
</robot>
