<regions version="1">
  <region number="1" name="r1"><owned>2.1 2.2 2.3 2.4 2.5 2.6 2.7 2.8 2.9 2.10 2.11 2.12 2.13 2.14 3.1 3.2 3.3 3.4 3.5 3.6 3.7 3.8 3.9 3.10 3.11 3.12 3.13 3.14 4.1 4.2 4.3 4.4 4.5 4.6 5.1 5.2 5.3 5.4 6.1 6.2 6.3 6.4 7.1 8.1 8.2 8.3 8.4 8.5 8.6 8.7 8.8 8.9 8.10 9.1 9.2 9.3 9.4 9.5 9.6 9.7 9.8 9.9 9.10 9.11 9.12 9.13 9.14 9.15 10.1 10.2 10.3 10.4 10.5 10.6 10.7 10.8 10.9 10.10 11.1 11.2 11.3 11.4 11.5 11.6</owned><shared></shared></region>
  <region number="2" name="r2"><owned></owned><shared></shared></region>
  <region number="3" name="r3"><owned></owned><shared></shared></region>
  <region number="4" name="r4"><owned></owned><shared></shared></region>
  <region number="5" name="r5"><owned></owned><shared></shared></region>
  <region number="6" name="r6"><owned></owned><shared></shared></region>
  <region number="7" name="r7"><owned></owned><shared></shared></region>
  <region number="8" name="r8"><owned></owned><shared></shared></region>
  <region number="9" name="r9"><owned></owned><shared></shared></region>
  <region number="10" name="r10"><owned></owned><shared></shared></region>
  <region number="11" name="r11"><owned></owned><shared></shared></region>
  <region number="12" name="r12"><owned></owned><shared></shared></region>
  <region number="13" name="r13"><owned></owned><shared></shared></region>
  <region number="14" name="r14"><owned></owned><shared></shared></region>
  <region number="15" name="r15"><owned></owned><shared></shared></region>
  <region number="16" name="r16"><owned></owned><shared></shared></region>
</regions>
