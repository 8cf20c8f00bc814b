<!-- The nodelet manager in which the fusion nodelets share memory. Every launch file starts
     its manager through this file, so the sanitizer build can preload its runtime into the
     (uninstrumented) manager executable: the sanitize flag of scripts/test.sh sets
     FUSION_SANITIZER_PRELOAD; otherwise it is empty and has no effect. -->
<launch>
  <arg name="manager" default="fusion_manager"/>
  <arg name="threads" default="4"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="$(arg threads)"/>
    <env name="LD_PRELOAD" value="$(optenv FUSION_SANITIZER_PRELOAD)"/>
  </node>
</launch>
