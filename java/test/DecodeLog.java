// Reads a marsim log with LCM's own Java reader (lcm.logging.Log) and decodes
// every event with the classes of marsim_types.jar, found as lcm-spy finds
// them: by the fingerprint in the message's first 8 bytes. Each message must
// decode and encode back to the very bytes it came from. The types a run's
// log does not hold (abort, atmosphere query and reply, acknowledgement) go through the same
// encode/decode round trip from messages made here.
// Prints "CHANNEL TYPE COUNT" per channel, then the run summary's typed
// fields as "summary FIELD VALUE"; exits 1 on any failure.
import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.EOFException;
import java.lang.reflect.Field;
import java.nio.ByteBuffer;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import java.util.TreeMap;
import lcm.lcm.LCMEncodable;
import lcm.logging.Log;

public class DecodeLog {
  static final Class<?>[] TYPES = {
      marsim.abort_t.class, marsim.atmosphere_model_t.class, marsim.atmosphere_query_t.class,
      marsim.atmosphere_reply_t.class, marsim.event_t.class, marsim.frame_ack_t.class,
      marsim.frame_tick_t.class, marsim.guidance_command_t.class, marsim.run_summary_t.class,
      marsim.taylor_step_t.class, marsim.vehicle_state_t.class};

  static byte[] encode(LCMEncodable m) throws Exception {
    ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    m.encode(new DataOutputStream(bytes));
    return bytes.toByteArray();
  }

  static void fail(String why) {
    System.err.println("DecodeLog: " + why);
    System.exit(1);
  }

  public static void main(String[] args) throws Exception {
    if (args.length != 1) fail("usage: DecodeLog LOG");
    Map<Long, Class<?>> byFingerprint = new HashMap<>();
    for (Class<?> c : TYPES) {
      long fp = c.getField("LCM_FINGERPRINT").getLong(null);
      if (byFingerprint.put(fp, c) != null) fail("two types share fingerprint " + fp);
    }
    Map<String, String> typeOf = new TreeMap<>();
    Map<String, Integer> count = new TreeMap<>();
    marsim.run_summary_t summary = null;
    Log log = new Log(args[0], "r");
    for (;;) {
      Log.Event e;
      try {
        e = log.readNext();
      } catch (EOFException end) {
        break;
      }
      if (e.data.length < 8) fail(e.channel + ": " + e.data.length + " bytes, no fingerprint");
      Class<?> c = byFingerprint.get(ByteBuffer.wrap(e.data, 0, 8).getLong());
      if (c == null) fail(e.channel + ": no marsim type has this message's fingerprint");
      LCMEncodable m = (LCMEncodable) c.getConstructor(byte[].class).newInstance((Object) e.data);
      if (!Arrays.equals(encode(m), e.data)) fail(e.channel + ": decoded and encoded again, the bytes differ");
      String prev = typeOf.put(e.channel, c.getSimpleName());
      if (prev != null && !prev.equals(c.getSimpleName())) fail(e.channel + " carries " + prev + " and " + c.getSimpleName());
      count.merge(e.channel, 1, Integer::sum);
      if (m instanceof marsim.run_summary_t) summary = (marsim.run_summary_t) m;
    }
    log.close();

    marsim.abort_t abort = new marsim.abort_t();
    abort.run_id = 7; abort.participant = "guidance"; abort.reason = "a test";
    marsim.atmosphere_query_t query = new marsim.atmosphere_query_t();
    query.request_id = 3; query.height_km = 10.5; query.latitude_deg = -4.5; query.longitude_deg = 137.4;
    marsim.atmosphere_reply_t reply = new marsim.atmosphere_reply_t();
    reply.request_id = 3; reply.density_kg_m3 = 0.01; reply.temperature_K = 210; reply.pressure_Pa = 600;
    reply.speed_of_sound_m_s = 230; reply.clamped = true;
    marsim.frame_ack_t ack = new marsim.frame_ack_t();
    ack.run_id = 7; ack.frame = 12; ack.participant = "logger"; ack.status = 0;
    for (LCMEncodable m : new LCMEncodable[] {abort, query, reply, ack}) {
      byte[] b = encode(m);
      LCMEncodable back = (LCMEncodable) m.getClass().getConstructor(byte[].class).newInstance((Object) b);
      if (!Arrays.equals(encode(back), b)) fail(m.getClass().getSimpleName() + ": round trip differs");
      typeOf.put("(made) " + m.getClass().getSimpleName(), m.getClass().getSimpleName());
      count.put("(made) " + m.getClass().getSimpleName(), 1);
    }

    for (String ch : typeOf.keySet()) System.out.println(ch + " " + typeOf.get(ch) + " " + count.get(ch));
    if (summary == null) fail("the log has no run_summary_t");
    for (Field f : marsim.run_summary_t.class.getFields()) {
      if (java.lang.reflect.Modifier.isStatic(f.getModifiers()) || f.getName().equals("summary_json")) continue;
      System.out.println("summary " + f.getName() + " " + f.get(summary));
    }
  }
}
