<robot name="broken">
  <link name="base">
</robot>
