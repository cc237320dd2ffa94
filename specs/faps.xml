<?xml version="1.0" encoding="UTF-8"?>
<!-- The 68 MPEG-4 facial animation parameters (FAPs).
  Sources (facts, not text): the project's MPEG-4 reference notes, sections 1-5, which trace
  each column to public implementations of ISO/IEC 14496-2 Annex C:
    names, units, uni/bidirectionality, positive motion, feature point moved:
      vAcademia Cal3D/Mpeg4FDP.cpp (a transcription of Table C-1), cross-checked with the
      Greta AU editor (Face.java) and the Xface FAP direction table (DeformableGeometry.cpp);
    FAP groups, quantiser steps, default I-frame ranges (quantised): the visage|SDK FBA
      decoder (FBADecoder.cpp);
    sides: Greta FAPType.java; left/right mirror FAPs: visage FAPs.cpp (interpolateLR).
  Corrections: FAP 19 is in IRISD (Xface scales it by MNS, a bug). Axis and sign are in the
  MPEG-4 frame: +x toward the subject's left, +y up, +z forward (right-handed); rotations are
  right-handed about the axis. Eyeball FAPs 23-28 are attached to the pupils 3.5/3.6 and the
  head rotations 48-50 to 7.1, the rotation centre, as vAcademia and Greta do. tongue_roll
  turns its two borders 6.3/6.4 in opposite senses, so it has no single axis. Descriptions
  are written for this project. The two high-level FAPs have no unit, axis or range here:
  their fields (viseme/expression selectors, blends) have their own ranges.
-->
<faps version="1">
  <fap number="1" name="viseme" unit="na" directionality="na" motion="high_level" direction="na" axis="none" sign="0" points="" group="1" quant="1" range="0" side="C" mirror="0">
    <description>High-level: a blend of two visemes (mouth shapes of speech)</description>
  </fap>
  <fap number="2" name="expression" unit="na" directionality="na" motion="high_level" direction="na" axis="none" sign="0" points="" group="1" quant="1" range="0" side="C" mirror="0">
    <description>High-level: a blend of two facial expressions, each with an intensity</description>
  </fap>
  <fap number="3" name="open_jaw" unit="MNS" directionality="unidirectional" motion="translation" direction="down" axis="y" sign="-1" points="2.1" group="2" quant="4" range="1080" side="C" mirror="0">
    <description>Lowers the jaw; the lip contour is driven by the lip FAPs, not by this one</description>
  </fap>
  <fap number="4" name="lower_t_midlip" unit="MNS" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="2.2" group="2" quant="2" range="600" side="C" mirror="0">
    <description>Moves the middle of the upper inner lip contour vertically</description>
  </fap>
  <fap number="5" name="raise_b_midlip" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="2.3" group="2" quant="2" range="1860" side="C" mirror="0">
    <description>Moves the middle of the lower inner lip contour vertically</description>
  </fap>
  <fap number="6" name="stretch_l_cornerlip" unit="MW" directionality="bidirectional" motion="translation" direction="left" axis="x" sign="+1" points="2.4" group="2" quant="2" range="600" side="L" mirror="7">
    <description>Moves the left corner of the inner lip contour sideways</description>
  </fap>
  <fap number="7" name="stretch_r_cornerlip" unit="MW" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="2.5" group="2" quant="2" range="600" side="R" mirror="6">
    <description>Moves the right corner of the inner lip contour sideways</description>
  </fap>
  <fap number="8" name="lower_t_lip_lm" unit="MNS" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="2.6" group="2" quant="2" range="600" side="L" mirror="9">
    <description>Moves the upper inner lip contour, halfway between its middle and the left corner, vertically</description>
  </fap>
  <fap number="9" name="lower_t_lip_rm" unit="MNS" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="2.7" group="2" quant="2" range="600" side="R" mirror="8">
    <description>Moves the upper inner lip contour, halfway between its middle and the right corner, vertically</description>
  </fap>
  <fap number="10" name="raise_b_lip_lm" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="2.8" group="2" quant="2" range="1860" side="L" mirror="11">
    <description>Moves the lower inner lip contour, halfway between its middle and the left corner, vertically</description>
  </fap>
  <fap number="11" name="raise_b_lip_rm" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="2.9" group="2" quant="2" range="1860" side="R" mirror="10">
    <description>Moves the lower inner lip contour, halfway between its middle and the right corner, vertically</description>
  </fap>
  <fap number="12" name="raise_l_cornerlip" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="2.4" group="2" quant="2" range="600" side="L" mirror="13">
    <description>Moves the left corner of the inner lip contour vertically</description>
  </fap>
  <fap number="13" name="raise_r_cornerlip" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="2.5" group="2" quant="2" range="600" side="R" mirror="12">
    <description>Moves the right corner of the inner lip contour vertically</description>
  </fap>
  <fap number="14" name="thrust_jaw" unit="MNS" directionality="unidirectional" motion="translation" direction="forward" axis="z" sign="+1" points="2.1" group="2" quant="1" range="600" side="C" mirror="0">
    <description>Pushes the jaw forward</description>
  </fap>
  <fap number="15" name="shift_jaw" unit="MW" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="2.1" group="2" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the jaw sideways</description>
  </fap>
  <fap number="16" name="push_b_lip" unit="MNS" directionality="bidirectional" motion="translation" direction="forward" axis="z" sign="+1" points="2.3" group="2" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the middle of the lower lip forward or back</description>
  </fap>
  <fap number="17" name="push_t_lip" unit="MNS" directionality="bidirectional" motion="translation" direction="forward" axis="z" sign="+1" points="2.2" group="2" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the middle of the upper lip forward or back</description>
  </fap>
  <fap number="18" name="depress_chin" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="2.10" group="2" quant="1" range="420" side="C" mirror="0">
    <description>Pushes the chin boss up, compressing the chin (as in sadness)</description>
  </fap>
  <fap number="19" name="close_t_l_eyelid" unit="IRISD" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="3.1" group="3" quant="1" range="1080" side="L" mirror="20">
    <description>Moves the left upper eyelid vertically; positive values close it</description>
  </fap>
  <fap number="20" name="close_t_r_eyelid" unit="IRISD" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="3.2" group="3" quant="1" range="1080" side="R" mirror="19">
    <description>Moves the right upper eyelid vertically; positive values close it</description>
  </fap>
  <fap number="21" name="close_b_l_eyelid" unit="IRISD" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="3.3" group="3" quant="1" range="600" side="L" mirror="22">
    <description>Moves the left lower eyelid vertically; positive values close it</description>
  </fap>
  <fap number="22" name="close_b_r_eyelid" unit="IRISD" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="3.4" group="3" quant="1" range="600" side="R" mirror="21">
    <description>Moves the right lower eyelid vertically; positive values close it</description>
  </fap>
  <fap number="23" name="yaw_l_eyeball" unit="AU" directionality="bidirectional" motion="rotation" direction="left" axis="y" sign="+1" points="3.5" group="3" quant="128" range="1200" side="L" mirror="24">
    <description>Turns the left eyeball horizontally</description>
  </fap>
  <fap number="24" name="yaw_r_eyeball" unit="AU" directionality="bidirectional" motion="rotation" direction="left" axis="y" sign="+1" points="3.6" group="3" quant="128" range="1200" side="R" mirror="23">
    <description>Turns the right eyeball horizontally</description>
  </fap>
  <fap number="25" name="pitch_l_eyeball" unit="AU" directionality="bidirectional" motion="rotation" direction="down" axis="x" sign="+1" points="3.5" group="3" quant="128" range="900" side="L" mirror="26">
    <description>Turns the left eyeball vertically</description>
  </fap>
  <fap number="26" name="pitch_r_eyeball" unit="AU" directionality="bidirectional" motion="rotation" direction="down" axis="x" sign="+1" points="3.6" group="3" quant="128" range="900" side="R" mirror="25">
    <description>Turns the right eyeball vertically</description>
  </fap>
  <fap number="27" name="thrust_l_eyeball" unit="ES" directionality="bidirectional" motion="translation" direction="forward" axis="z" sign="+1" points="3.5" group="3" quant="1" range="600" side="L" mirror="28">
    <description>Moves the left eyeball forward or back in its socket</description>
  </fap>
  <fap number="28" name="thrust_r_eyeball" unit="ES" directionality="bidirectional" motion="translation" direction="forward" axis="z" sign="+1" points="3.6" group="3" quant="1" range="600" side="R" mirror="27">
    <description>Moves the right eyeball forward or back in its socket</description>
  </fap>
  <fap number="29" name="dilate_l_pupil" unit="IRISD" directionality="bidirectional" motion="dilation" direction="growing" axis="none" sign="0" points="3.5" group="3" quant="1" range="420" side="L" mirror="30">
    <description>Widens or narrows the left pupil</description>
  </fap>
  <fap number="30" name="dilate_r_pupil" unit="IRISD" directionality="bidirectional" motion="dilation" direction="growing" axis="none" sign="0" points="3.6" group="3" quant="1" range="420" side="R" mirror="29">
    <description>Widens or narrows the right pupil</description>
  </fap>
  <fap number="31" name="raise_l_i_eyebrow" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="4.1" group="4" quant="2" range="900" side="L" mirror="32">
    <description>Moves the inner end of the left eyebrow vertically</description>
  </fap>
  <fap number="32" name="raise_r_i_eyebrow" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="4.2" group="4" quant="2" range="900" side="R" mirror="31">
    <description>Moves the inner end of the right eyebrow vertically</description>
  </fap>
  <fap number="33" name="raise_l_m_eyebrow" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="4.3" group="4" quant="2" range="900" side="L" mirror="34">
    <description>Moves the highest point of the left eyebrow vertically</description>
  </fap>
  <fap number="34" name="raise_r_m_eyebrow" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="4.4" group="4" quant="2" range="900" side="R" mirror="33">
    <description>Moves the highest point of the right eyebrow vertically</description>
  </fap>
  <fap number="35" name="raise_l_o_eyebrow" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="4.5" group="4" quant="2" range="900" side="L" mirror="36">
    <description>Moves the outer end of the left eyebrow vertically</description>
  </fap>
  <fap number="36" name="raise_r_o_eyebrow" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="4.6" group="4" quant="2" range="900" side="R" mirror="35">
    <description>Moves the outer end of the right eyebrow vertically</description>
  </fap>
  <fap number="37" name="squeeze_l_eyebrow" unit="ES" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="4.1" group="4" quant="1" range="900" side="L" mirror="38">
    <description>Moves the left eyebrow sideways; positive values draw it toward the nose</description>
  </fap>
  <fap number="38" name="squeeze_r_eyebrow" unit="ES" directionality="bidirectional" motion="translation" direction="left" axis="x" sign="+1" points="4.2" group="4" quant="1" range="900" side="R" mirror="37">
    <description>Moves the right eyebrow sideways; positive values draw it toward the nose</description>
  </fap>
  <fap number="39" name="puff_l_cheek" unit="ES" directionality="bidirectional" motion="translation" direction="left" axis="x" sign="+1" points="5.1" group="5" quant="2" range="900" side="L" mirror="40">
    <description>Moves the left cheek sideways; positive values puff it out</description>
  </fap>
  <fap number="40" name="puff_r_cheek" unit="ES" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="5.2" group="5" quant="2" range="900" side="R" mirror="39">
    <description>Moves the right cheek sideways; positive values puff it out</description>
  </fap>
  <fap number="41" name="lift_l_cheek" unit="ENS" directionality="unidirectional" motion="translation" direction="up" axis="y" sign="+1" points="5.3" group="5" quant="2" range="600" side="L" mirror="42">
    <description>Raises the left cheekbone</description>
  </fap>
  <fap number="42" name="lift_r_cheek" unit="ENS" directionality="unidirectional" motion="translation" direction="up" axis="y" sign="+1" points="5.4" group="5" quant="2" range="600" side="R" mirror="41">
    <description>Raises the right cheekbone</description>
  </fap>
  <fap number="43" name="shift_tongue_tip" unit="MW" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="6.1" group="6" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the tip of the tongue sideways</description>
  </fap>
  <fap number="44" name="raise_tongue_tip" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="6.1" group="6" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the tip of the tongue vertically</description>
  </fap>
  <fap number="45" name="thrust_tongue_tip" unit="MW" directionality="bidirectional" motion="translation" direction="forward" axis="z" sign="+1" points="6.1" group="6" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the tip of the tongue forward or back</description>
  </fap>
  <fap number="46" name="raise_tongue" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="6.2" group="6" quant="1" range="1080" side="C" mirror="0">
    <description>Moves the body of the tongue vertically</description>
  </fap>
  <fap number="47" name="tongue_roll" unit="AU" directionality="unidirectional" motion="rotation" direction="concave upward" axis="none" sign="0" points="6.3 6.4" group="6" quant="512" range="1080" side="C" mirror="0">
    <description>Curls the sides of the tongue up into a U shape</description>
  </fap>
  <fap number="48" name="head_pitch" unit="AU" directionality="bidirectional" motion="rotation" direction="down" axis="x" sign="+1" points="7.1" group="7" quant="170" range="1860" side="C" mirror="0">
    <description>Nods the head about the top of the spine</description>
  </fap>
  <fap number="49" name="head_yaw" unit="AU" directionality="bidirectional" motion="rotation" direction="left" axis="y" sign="+1" points="7.1" group="7" quant="170" range="1860" side="C" mirror="0">
    <description>Turns the head to either side about the top of the spine</description>
  </fap>
  <fap number="50" name="head_roll" unit="AU" directionality="bidirectional" motion="rotation" direction="right" axis="z" sign="+1" points="7.1" group="7" quant="170" range="1860" side="C" mirror="0">
    <description>Tilts the head toward either shoulder about the top of the spine</description>
  </fap>
  <fap number="51" name="lower_t_midlip_o" unit="MNS" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="8.1" group="8" quant="2" range="600" side="C" mirror="0">
    <description>Moves the middle of the upper outer lip contour vertically</description>
  </fap>
  <fap number="52" name="raise_b_midlip_o" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="8.2" group="8" quant="2" range="1860" side="C" mirror="0">
    <description>Moves the middle of the lower outer lip contour vertically</description>
  </fap>
  <fap number="53" name="stretch_l_cornerlip_o" unit="MW" directionality="bidirectional" motion="translation" direction="left" axis="x" sign="+1" points="8.3" group="8" quant="2" range="600" side="L" mirror="54">
    <description>Moves the left corner of the outer lip contour sideways</description>
  </fap>
  <fap number="54" name="stretch_r_cornerlip_o" unit="MW" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="8.4" group="8" quant="2" range="600" side="R" mirror="53">
    <description>Moves the right corner of the outer lip contour sideways</description>
  </fap>
  <fap number="55" name="lower_t_lip_lm_o" unit="MNS" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="8.5" group="8" quant="2" range="600" side="L" mirror="56">
    <description>Moves the upper outer lip contour, halfway between its middle and the left corner, vertically</description>
  </fap>
  <fap number="56" name="lower_t_lip_rm_o" unit="MNS" directionality="bidirectional" motion="translation" direction="down" axis="y" sign="-1" points="8.6" group="8" quant="2" range="600" side="R" mirror="55">
    <description>Moves the upper outer lip contour, halfway between its middle and the right corner, vertically</description>
  </fap>
  <fap number="57" name="raise_b_lip_lm_o" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="8.7" group="8" quant="2" range="1860" side="L" mirror="58">
    <description>Moves the lower outer lip contour, halfway between its middle and the left corner, vertically</description>
  </fap>
  <fap number="58" name="raise_b_lip_rm_o" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="8.8" group="8" quant="2" range="1860" side="R" mirror="57">
    <description>Moves the lower outer lip contour, halfway between its middle and the right corner, vertically</description>
  </fap>
  <fap number="59" name="raise_l_cornerlip_o" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="8.3" group="8" quant="2" range="600" side="L" mirror="60">
    <description>Moves the left corner of the outer lip contour vertically</description>
  </fap>
  <fap number="60" name="raise_r_cornerlip_o" unit="MNS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="8.4" group="8" quant="2" range="600" side="R" mirror="59">
    <description>Moves the right corner of the outer lip contour vertically</description>
  </fap>
  <fap number="61" name="stretch_l_nose" unit="ENS" directionality="bidirectional" motion="translation" direction="left" axis="x" sign="+1" points="9.1" group="9" quant="1" range="540" side="L" mirror="62">
    <description>Moves the left side of the nose (nostril) sideways</description>
  </fap>
  <fap number="62" name="stretch_r_nose" unit="ENS" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="9.2" group="9" quant="1" range="540" side="R" mirror="61">
    <description>Moves the right side of the nose (nostril) sideways</description>
  </fap>
  <fap number="63" name="raise_nose" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="9.3" group="9" quant="1" range="680" side="C" mirror="0">
    <description>Moves the tip of the nose vertically</description>
  </fap>
  <fap number="64" name="bend_nose" unit="ENS" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="9.3" group="9" quant="1" range="900" side="C" mirror="0">
    <description>Moves the tip of the nose sideways</description>
  </fap>
  <fap number="65" name="raise_l_ear" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="10.1" group="10" quant="1" range="900" side="L" mirror="66">
    <description>Moves the left ear vertically</description>
  </fap>
  <fap number="66" name="raise_r_ear" unit="ENS" directionality="bidirectional" motion="translation" direction="up" axis="y" sign="+1" points="10.2" group="10" quant="1" range="900" side="R" mirror="65">
    <description>Moves the right ear vertically</description>
  </fap>
  <fap number="67" name="pull_l_ear" unit="ENS" directionality="bidirectional" motion="translation" direction="left" axis="x" sign="+1" points="10.3" group="10" quant="1" range="900" side="L" mirror="68">
    <description>Moves the left ear sideways</description>
  </fap>
  <fap number="68" name="pull_r_ear" unit="ENS" directionality="bidirectional" motion="translation" direction="right" axis="x" sign="-1" points="10.4" group="10" quant="1" range="900" side="R" mirror="67">
    <description>Moves the right ear sideways</description>
  </fap>
</faps>
