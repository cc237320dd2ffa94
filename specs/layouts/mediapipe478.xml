<?xml version="1.0" encoding="UTF-8"?>
<!-- MediaPipe's face mesh (Face Landmarker / Face Mesh): 468 landmarks, or 478 with iris
  refinement (468..472 the subject's right iris, centre first; 473..477 the left), as fapkit
  reads it: for each landmark it gives a region, the MPEG-4 feature point it is, where it is one,
  and the region (specs/regions.xml) whose quadratic map it follows.

  Which landmarks are listed: those whose place on the face MediaPipe documents, the index sets
  of its own drawing code (mediapipe/python/solutions/face_mesh_connections.py: lips, eyes,
  brows, irises, face oval, nose) and of the attention model's contours
  (mediapipe/modules/face_landmark/tensors_to_face_landmarks_with_attention.pbtxt). The other
  mesh vertices (cheeks, forehead and temples inside the oval) have no documented meaning and
  belong to no region: they are read, drawn and otherwise unused. Sides are the subject's:
  33, 61 and 468 are on the subject's right, the image's left. MediaPipe's own code names sides
  both ways (the connection sets by the subject, the attention model by the viewer); geometry
  decides here, and tests/test_landmarks_layout.cpp checks every listed landmark's side on the
  real 478-point portrait of the corpus.

  Feature points (the project's notes on landmark layouts, section 4): lip corners 61/291 and
  78/308, lip middles 0/17 and 13/14, eye corners 33/133 and 263/362, lid middles 159/145 and
  386/374 and the chin 152 are the contours' ends and middles; lip points at halfway (39/269,
  181/405, 81/311, 178/402), the Cupid's bow peaks 37/267, the brow ends and tops (upper edge:
  70/107, 300/336, 105/334) and the nose tip 4 (the most anterior midline vertex of the
  canonical model; 1, which many users call the tip, lies 6.6 mm lower) are the nearest
  contour points. 9.15 = 2 is derived from the drawing graph: 2 is where the nostril-base
  chains 98-97-2 and 2-326-327 meet the midline chain 4-1-19-94-2. The nostrils' outer edges,
  the nasal bone, the jaw angles and chin corners, the lid creases and the cheeks are not given.

  Pupils: the iris centres 468 and 473 when the file has 478 points. With 468 points (no iris
  refinement) each pupil is the midpoint of its eye's corners, as for the 68-point layout
  (specs/layouts/ibug68.xml says why the corners and not the lids). The first <pupil> rule of a
  feature point whose landmarks the file has is used.

  Coordinates: MediaPipe writes x and y as fractions of the image's width and height. They are
  made pixels (x times the width, y times the height) before anything is measured, which needs
  the image size; without it the image is taken to be square.
-->
<layout version="1" name="mediapipe478" points="468 478">
  <!-- aligned pupils: the eye corners, the nasal bridge and ridge, the oval at eye and cheek level -->
  <rigid from="33 133 362 263 168 6 197 127 234 356 454"/>
  <pupil fp="3.6" from="468"/>     <!-- right iris centre (478 points) -->
  <pupil fp="3.5" from="473"/>     <!-- left iris centre (478 points) -->
  <pupil fp="3.6" from="33 133"/>  <!-- right eye corners (468 points) -->
  <pupil fp="3.5" from="362 263"/> <!-- left eye corners (468 points) -->

  <!-- right brow, upper edge, outer to inner -->
  <landmark index="70" fp="4.6" region="1"/>
  <landmark index="63" region="1"/>
  <landmark index="105" fp="4.4" region="1"/>
  <landmark index="66" region="1"/>
  <landmark index="107" fp="4.2" region="1"/>
  <!-- right brow, lower edge, outer to inner -->
  <landmark index="46" region="1"/>
  <landmark index="53" region="1"/>
  <landmark index="52" region="1"/>
  <landmark index="65" region="1"/>
  <landmark index="55" region="1"/>
  <!-- face oval over the right forehead, from the temple to the top -->
  <landmark index="21" region="1"/>
  <landmark index="54" region="1"/>
  <landmark index="103" region="1"/>
  <landmark index="67" region="1"/>
  <landmark index="109" region="1"/>
  <!-- left brow, upper edge, outer to inner -->
  <landmark index="300" fp="4.5" region="2"/>
  <landmark index="293" region="2"/>
  <landmark index="334" fp="4.3" region="2"/>
  <landmark index="296" region="2"/>
  <landmark index="336" fp="4.1" region="2"/>
  <!-- left brow, lower edge, outer to inner -->
  <landmark index="276" region="2"/>
  <landmark index="283" region="2"/>
  <landmark index="282" region="2"/>
  <landmark index="295" region="2"/>
  <landmark index="285" region="2"/>
  <!-- face oval over the left forehead, from the temple to the top -->
  <landmark index="251" region="2"/>
  <landmark index="284" region="2"/>
  <landmark index="332" region="2"/>
  <landmark index="297" region="2"/>
  <landmark index="338" region="2"/>
  <!-- top of the face oval, on the midline -->
  <landmark index="10" region="3"/>
  <!-- nasal midline from between the eyes down the ridge to the tip and the subnasale -->
  <landmark index="168" region="3"/>
  <landmark index="6" region="3"/>
  <landmark index="197" region="3"/>
  <landmark index="195" region="3"/>
  <landmark index="5" region="3"/>
  <landmark index="4" fp="9.3" region="3"/>
  <landmark index="1" region="3"/>
  <landmark index="19" region="3"/>
  <landmark index="94" region="3"/>
  <landmark index="2" fp="9.15" region="3"/>
  <!-- right eye: corners and the upper lid margin -->
  <landmark index="33" fp="3.12" region="4"/>
  <landmark index="246" region="4"/>
  <landmark index="161" region="4"/>
  <landmark index="160" region="4"/>
  <landmark index="159" fp="3.2" region="4"/>
  <landmark index="158" region="4"/>
  <landmark index="157" region="4"/>
  <landmark index="173" region="4"/>
  <landmark index="133" fp="3.8" region="4"/>
  <!-- left eye: corners and the upper lid margin -->
  <landmark index="263" fp="3.7" region="5"/>
  <landmark index="466" region="5"/>
  <landmark index="388" region="5"/>
  <landmark index="387" region="5"/>
  <landmark index="386" fp="3.1" region="5"/>
  <landmark index="385" region="5"/>
  <landmark index="384" region="5"/>
  <landmark index="398" region="5"/>
  <landmark index="362" fp="3.11" region="5"/>
  <!-- right lower lid margin, outer to inner -->
  <landmark index="7" region="6"/>
  <landmark index="163" region="6"/>
  <landmark index="144" region="6"/>
  <landmark index="145" fp="3.4" region="6"/>
  <landmark index="153" region="6"/>
  <landmark index="154" region="6"/>
  <landmark index="155" region="6"/>
  <!-- left lower lid margin, outer to inner -->
  <landmark index="249" region="7"/>
  <landmark index="390" region="7"/>
  <landmark index="373" region="7"/>
  <landmark index="374" fp="3.3" region="7"/>
  <landmark index="380" region="7"/>
  <landmark index="381" region="7"/>
  <landmark index="382" region="7"/>
  <!-- right ala and nostril base -->
  <landmark index="98" region="8"/>
  <landmark index="97" region="8"/>
  <landmark index="64" region="8"/>
  <landmark index="48" region="8"/>
  <landmark index="115" region="8"/>
  <landmark index="220" region="8"/>
  <landmark index="45" region="8"/>
  <!-- left ala and nostril base -->
  <landmark index="327" region="9"/>
  <landmark index="326" region="9"/>
  <landmark index="294" region="9"/>
  <landmark index="278" region="9"/>
  <landmark index="344" region="9"/>
  <landmark index="440" region="9"/>
  <landmark index="275" region="9"/>
  <!-- face oval on the right, from the temple down to the jaw -->
  <landmark index="162" region="10"/>
  <landmark index="127" region="10"/>
  <landmark index="234" region="10"/>
  <landmark index="93" region="10"/>
  <landmark index="132" region="10"/>
  <landmark index="58" region="10"/>
  <!-- face oval on the left, from the temple down to the jaw -->
  <landmark index="389" region="11"/>
  <landmark index="356" region="11"/>
  <landmark index="454" region="11"/>
  <landmark index="323" region="11"/>
  <landmark index="361" region="11"/>
  <landmark index="288" region="11"/>
  <!-- upper lip, outer contour, right to left (corners excluded) -->
  <landmark index="185" region="12"/>
  <landmark index="40" region="12"/>
  <landmark index="39" fp="8.6" region="12"/>
  <landmark index="37" fp="8.9" region="12"/>
  <landmark index="0" fp="8.1" region="12"/>
  <landmark index="267" fp="8.10" region="12"/>
  <landmark index="269" fp="8.5" region="12"/>
  <landmark index="270" region="12"/>
  <landmark index="409" region="12"/>
  <!-- upper lip, inner contour, right to left -->
  <landmark index="191" region="12"/>
  <landmark index="80" region="12"/>
  <landmark index="81" fp="2.7" region="12"/>
  <landmark index="82" region="12"/>
  <landmark index="13" fp="2.2" region="12"/>
  <landmark index="312" region="12"/>
  <landmark index="311" fp="2.6" region="12"/>
  <landmark index="310" region="12"/>
  <landmark index="415" region="12"/>
  <!-- lower lip, outer contour, right to left -->
  <landmark index="146" region="13"/>
  <landmark index="91" region="13"/>
  <landmark index="181" fp="8.8" region="13"/>
  <landmark index="84" region="13"/>
  <landmark index="17" fp="8.2" region="13"/>
  <landmark index="314" region="13"/>
  <landmark index="405" fp="8.7" region="13"/>
  <landmark index="321" region="13"/>
  <landmark index="375" region="13"/>
  <!-- lower lip, inner contour, right to left -->
  <landmark index="95" region="13"/>
  <landmark index="88" region="13"/>
  <landmark index="178" fp="2.9" region="13"/>
  <landmark index="87" region="13"/>
  <landmark index="14" fp="2.3" region="13"/>
  <landmark index="317" region="13"/>
  <landmark index="402" fp="2.8" region="13"/>
  <landmark index="318" region="13"/>
  <landmark index="324" region="13"/>
  <!-- right mouth corner: outer and inner contour -->
  <landmark index="61" fp="8.4" region="14"/>
  <landmark index="78" fp="2.5" region="14"/>
  <!-- left mouth corner: outer and inner contour -->
  <landmark index="291" fp="8.3" region="15"/>
  <landmark index="308" fp="2.4" region="15"/>
  <!-- face oval around the chin, right jaw to left jaw -->
  <landmark index="172" region="16"/>
  <landmark index="136" region="16"/>
  <landmark index="150" region="16"/>
  <landmark index="149" region="16"/>
  <landmark index="176" region="16"/>
  <landmark index="148" region="16"/>
  <landmark index="152" fp="2.1" region="16"/>
  <landmark index="377" region="16"/>
  <landmark index="400" region="16"/>
  <landmark index="378" region="16"/>
  <landmark index="379" region="16"/>
  <landmark index="365" region="16"/>
  <landmark index="397" region="16"/>
</layout>
